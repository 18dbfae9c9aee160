//! The language of the labels: English by default, Chinese on request.

/// Label language.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Lang {
    /// English labels (DejaVu Sans).
    #[default]
    En,
    /// Chinese labels (WenQuanYi Micro Hei).
    Zh,
}

impl Lang {
    /// The code used on the command line: `en` or `zh`.
    pub fn code(self) -> &'static str {
        match self {
            Self::En => "en",
            Self::Zh => "zh",
        }
    }

    /// The language's name, for messages.
    pub fn name(self) -> &'static str {
        match self {
            Self::En => "English",
            Self::Zh => "Chinese",
        }
    }

    /// The label in this language: `en` or `zh`.
    #[inline]
    pub fn pick<'a>(self, en: &'a str, zh: &'a str) -> &'a str {
        match self {
            Self::En => en,
            Self::Zh => zh,
        }
    }

    /// The name of handle `handle` (0-based): the official Chinese name or an English one.
    pub fn handle_name(self, dragon: &dragon_core::Dragon, handle: usize) -> String {
        match self {
            Self::En => {
                if handle == 0 {
                    "head front".to_string()
                } else {
                    dragon.handle_name_en(handle)
                }
            }
            Self::Zh => dragon.handle_name(handle),
        }
    }

    /// The name of bench `bench` (0-based) with its 1-based number, e.g. "bench 9 (body 8)".
    pub fn bench_name(self, dragon: &dragon_core::Dragon, bench: usize) -> String {
        match self {
            Self::En => format!("bench {} ({})", bench + 1, dragon.bench_name_en(bench)),
            Self::Zh => format!("第{}条板凳（{}）", bench + 1, dragon.bench_name(bench)),
        }
    }
}

impl std::str::FromStr for Lang {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.to_ascii_lowercase().as_str() {
            "en" | "english" => Ok(Self::En),
            "zh" | "cn" | "chinese" => Ok(Self::Zh),
            _ => Err(format!("unknown label language `{s}`: use `en` or `zh`")),
        }
    }
}

impl std::fmt::Display for Lang {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.code())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_codes_and_rejects_others() {
        assert_eq!("zh".parse::<Lang>(), Ok(Lang::Zh));
        assert_eq!("EN".parse::<Lang>(), Ok(Lang::En));
        assert!("fr".parse::<Lang>().is_err());
    }

    #[test]
    fn names_follow_the_language() {
        let d = dragon_core::Dragon::CONTEST;
        assert_eq!(Lang::Zh.handle_name(&d, 223), "龙尾（后）");
        assert_eq!(Lang::En.handle_name(&d, 223), "tail rear");
        assert_eq!(Lang::En.bench_name(&d, 8), "bench 9 (body 8)");
    }
}
