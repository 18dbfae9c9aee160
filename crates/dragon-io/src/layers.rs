//! A configuration in layers: the `--config` file, then every table of a `--route FILE` laid
//! over it. The route file's `[route]` replaces the configuration's whole (a route is one
//! description, not keys to mix), and its other tables (`[dragon]`, `[tempo]`, ...) merge key
//! by key, so a route file that describes its team runs that team. What the file gave is
//! kept, to be named on stderr.
//!
//! Each file is read and checked on its own first, so a bad key is reported with its own
//! file and line; the layered tables are then checked again as one configuration, for the
//! limits that join keys of both (a table's size depends on the number of benches).

use std::path::Path;

use crate::config::{Config, ConfigError};

/// One key a route file gave: `dragon.benches` and its value as TOML writes it (`50`).
#[derive(Clone, Debug, PartialEq)]
pub struct Taken {
    /// The dotted key, or `route` for the whole route table.
    pub key: String,
    /// The value, or for `route` its segment count (`5 segments`).
    pub value: String,
}

impl std::fmt::Display for Taken {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.key == "route" {
            write!(f, "[route] ({})", self.value)
        } else {
            write!(f, "{} = {}", self.key, self.value)
        }
    }
}

/// The configuration's tables as the files give them, before any flag.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Layers {
    /// The tables, laid over each other.
    pub tables: toml::Table,
    /// What the route file gave, in the file's order of tables and keys.
    pub taken: Vec<Taken>,
}

/// The tables of the configuration file at `path`, checked as a whole configuration.
pub fn read_tables(path: &Path) -> Result<toml::Table, ConfigError> {
    let (text, origin) = Config::read_text(path)?;
    Config::from_toml(&text, &origin)?;
    toml::from_str(&text).map_err(|e| ConfigError::Parse(format!("{origin}: {}", e.message())))
}

impl Layers {
    /// The tables of `config` (none: every key at its contest value) with every table of
    /// `route` laid over them.
    pub fn load(config: Option<&Path>, route: Option<&Path>) -> Result<Self, ConfigError> {
        let mut layers = Self {
            tables: config.map(read_tables).transpose()?.unwrap_or_default(),
            taken: Vec::new(),
        };
        if let Some(path) = route {
            let file = read_tables(path)?;
            if !file.contains_key("route") {
                return Err(ConfigError::Value {
                    key: "route".into(),
                    reason: format!("{} has no [route] table", path.display()),
                });
            }
            layers.lay_over(file);
        }
        Ok(layers)
    }

    /// Lay `file`'s tables over these: `[route]` replaces, every other table merges key by
    /// key.
    pub fn lay_over(&mut self, file: toml::Table) {
        for (name, value) in file {
            match value {
                toml::Value::Table(keys) if name != "route" => {
                    let into = self
                        .tables
                        .entry(name.clone())
                        .or_insert_with(|| toml::Value::Table(toml::Table::new()));
                    for (key, v) in keys {
                        self.taken.push(Taken {
                            key: format!("{name}.{key}"),
                            value: v.to_string(),
                        });
                        if let toml::Value::Table(t) = into {
                            t.insert(key, v);
                        }
                    }
                }
                value => {
                    let segments = value
                        .get("segment")
                        .and_then(toml::Value::as_array)
                        .map_or(0, Vec::len);
                    self.taken.push(Taken {
                        key: name.clone(),
                        value: format!(
                            "{segments} segment{}",
                            if segments == 1 { "" } else { "s" }
                        ),
                    });
                    self.tables.insert(name, value);
                }
            }
        }
    }

    /// The layered configuration, checked as one.
    pub fn config(&self) -> Result<Config, ConfigError> {
        let text = toml::to_string(&self.tables)
            .map_err(|e| ConfigError::Parse(format!("configuration: {e}")))?;
        Config::from_written_toml(&text, "the configuration and the route file")
    }

    /// The layered tables as JSON, the `config` of an explorer request.
    pub fn json(&self) -> Result<serde_json::Value, ConfigError> {
        serde_json::to_value(&self.tables)
            .map_err(|e| ConfigError::Parse(format!("configuration: {e}")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(text: &str) -> toml::Table {
        toml::from_str(text).unwrap()
    }

    #[test]
    fn a_route_file_replaces_the_route_and_merges_other_tables_key_by_key() {
        let mut layers = Layers {
            tables: table(
                "[dragon]\nbenches = 100\nwidth_m = 0.4\n[route]\nhead_speed_m_s = 2.0\n\
                 [[route.segment]]\nkind = \"line\"\nlength_m = 5.0\n",
            ),
            taken: Vec::new(),
        };
        layers.lay_over(table(
            "[dragon]\nbenches = 50\n[route]\n[[route.segment]]\nkind = \"arc\"\n\
             radius_m = 3.0\nangle_deg = 90.0\n[[route.segment]]\nkind = \"line\"\nlength_m = 1.0\n",
        ));
        let config = layers.config().unwrap();
        assert_eq!(config.dragon.benches, 50);
        assert_eq!(config.dragon.width_m, 0.4, "a key the file lacks stays");
        let route = config.route.unwrap();
        assert_eq!(route.segment.len(), 2);
        assert_eq!(route.segment[0]["kind"].as_str(), Some("arc"));
        assert_eq!(
            route.head_speed_m_s, 1.0,
            "the route is replaced whole, not merged"
        );
        let named: Vec<String> = layers.taken.iter().map(Taken::to_string).collect();
        assert_eq!(named, ["dragon.benches = 50", "[route] (2 segments)"]);
    }

    #[test]
    fn keys_of_both_files_are_checked_together() {
        let mut layers = Layers {
            tables: table("[coil]\nstep_s = 0.1\n"),
            taken: Vec::new(),
        };
        assert!(layers.config().is_ok(), "3001 columns of 224 handles fit");
        layers.lay_over(table("[dragon]\nbenches = 5000\n"));
        let e = layers.config().unwrap_err().to_string();
        assert!(e.starts_with("coil.step_s: "), "{e}");
    }
}
