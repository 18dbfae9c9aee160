//! The configuration flags, in groups under their help headings. Each subcommand takes only
//! the groups that apply to it, so its `--help` lists no flag it would ignore. A group writes
//! its own keys into the configuration ([`FlagGroup::apply`]); the set of groups a subcommand
//! takes declares which section `--pitch` and `--head-speed` write ([`MotionKeys`]), and the
//! configuration is validated once, after every flag is in.

use std::path::PathBuf;

use clap::Args;
use dragon_io::Config;

/// Where the configuration comes from and where results go: what the file flags give.
#[derive(Clone, Debug, Default)]
pub struct Sources {
    /// TOML configuration file.
    pub config: Option<PathBuf>,
    /// A TOML file laid over the configuration: its `[route]` replaces the configuration's,
    /// its other tables merge key by key.
    pub route: Option<PathBuf>,
    /// Print exactly one JSON document on stdout instead of tables.
    pub json: bool,
    /// Directory for result files.
    pub out: PathBuf,
}

/// Which section `--pitch` and `--head-speed` write: `[coil]` for questions 1–3, `[turn]` for
/// questions 4–5 and the route commands.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MotionKeys {
    /// `coil.pitch_m` and `coil.head_speed_m_s`.
    Coil,
    /// `turn.pitch_m` and `turn.head_speed_m_s`.
    Turn,
}

/// The configuration the flags write into, and which key each flag given has set (for the
/// line that names what a route file gave and which flag overrides it).
pub struct Settings {
    /// The configuration, flags applied as they come.
    pub config: Config,
    /// The section of `--pitch` and `--head-speed`.
    pub motion: MotionKeys,
    /// (key, flag) of every flag given.
    pub written: Vec<(&'static str, &'static str)>,
}

impl Settings {
    /// Write `value`, when the flag `flag` gave one, into the key `key` at `slot`.
    pub fn put<T>(
        &mut self,
        value: Option<T>,
        flag: &'static str,
        key: &'static str,
        slot: impl FnOnce(&mut Config) -> &mut T,
    ) {
        if let Some(v) = value {
            *slot(&mut self.config) = v;
            self.written.push((key, flag));
        }
    }
}

/// One group of flags.
pub trait FlagGroup {
    /// Where the configuration comes from and where results go, if the group says.
    fn sources(&self, _: &mut Sources) {}

    /// Write the keys this group's flags give.
    fn apply(&self, _: &mut Settings) {}
}

/// The configuration file and where the results go.
#[derive(Args, Clone, Debug, Default)]
pub struct FileFlags {
    /// TOML configuration file (every key optional; contest values by default).
    #[arg(long, value_name = "FILE", help_heading = "Input")]
    pub config: Option<PathBuf>,
    /// Print exactly one JSON document on stdout instead of tables.
    #[arg(long, help_heading = "Output")]
    pub json: bool,
    /// Directory for result files.
    #[arg(
        long,
        value_name = "DIR",
        default_value = "results",
        help_heading = "Output"
    )]
    pub out: PathBuf,
}

impl FlagGroup for FileFlags {
    fn sources(&self, to: &mut Sources) {
        to.config.clone_from(&self.config);
        to.json = self.json;
        to.out.clone_from(&self.out);
    }
}

/// The dragon itself.
#[derive(Args, Clone, Debug, Default)]
pub struct DragonFlags {
    /// Number of benches, head + body + tail (dragon.benches).
    #[arg(
        long,
        allow_negative_numbers = true,
        value_name = "N",
        help_heading = "Dragon"
    )]
    pub benches: Option<i64>,
    /// Board width in metres (dragon.width_m); also --board-width, beside the animation's
    /// --frame-width in pixels.
    #[arg(
        long,
        allow_negative_numbers = true,
        value_name = "M",
        visible_alias = "board-width",
        help_heading = "Dragon"
    )]
    pub width: Option<f64>,
}

impl FlagGroup for DragonFlags {
    fn apply(&self, to: &mut Settings) {
        to.put(self.benches, "--benches", "dragon.benches", |c| {
            &mut c.dragon.benches
        });
        to.put(self.width, "--width", "dragon.width_m", |c| {
            &mut c.dragon.width_m
        });
    }
}

/// The spiral and the head's speed, in the section of the subcommand's question.
#[derive(Args, Clone, Debug, Default)]
pub struct MotionFlags {
    /// Spiral pitch in metres (coil.pitch_m for questions 1–3, turn.pitch_m for 4–5 and the
    /// route commands).
    #[arg(
        long,
        allow_negative_numbers = true,
        value_name = "M",
        help_heading = "Coil and turn"
    )]
    pub pitch: Option<f64>,
    /// Head speed in m/s (coil.head_speed_m_s for questions 1–3, turn.head_speed_m_s for 4–5
    /// and the route commands).
    #[arg(
        long,
        allow_negative_numbers = true,
        value_name = "M/S",
        help_heading = "Coil and turn"
    )]
    pub head_speed: Option<f64>,
}

impl FlagGroup for MotionFlags {
    fn apply(&self, to: &mut Settings) {
        match to.motion {
            MotionKeys::Coil => {
                to.put(self.pitch, "--pitch", "coil.pitch_m", |c| {
                    &mut c.coil.pitch_m
                });
                to.put(
                    self.head_speed,
                    "--head-speed",
                    "coil.head_speed_m_s",
                    |c| &mut c.coil.head_speed_m_s,
                );
            }
            MotionKeys::Turn => {
                to.put(self.pitch, "--pitch", "turn.pitch_m", |c| {
                    &mut c.turn.pitch_m
                });
                to.put(
                    self.head_speed,
                    "--head-speed",
                    "turn.head_speed_m_s",
                    |c| &mut c.turn.head_speed_m_s,
                );
            }
        }
    }
}

/// A group of one numeric flag under "Coil and turn" that writes one key.
macro_rules! number_flag {
    (
        $(#[$doc:meta])* $name:ident {
            $(#[$flag_doc:meta])* $field:ident, $value_name:literal,
            $flag:literal => $key:literal, $($path:ident).+
        }
    ) => {
        $(#[$doc])*
        #[derive(Args, Clone, Debug, Default)]
        pub struct $name {
            $(#[$flag_doc])*
            #[arg(
                long,
                allow_negative_numbers = true,
                value_name = $value_name,
                help_heading = "Coil and turn"
            )]
            pub $field: Option<f64>,
        }

        impl FlagGroup for $name {
            fn apply(&self, to: &mut Settings) {
                to.put(self.$field, $flag, $key, |c| &mut c.$($path).+);
            }
        }
    };
}

number_flag! {
    /// Where the head starts coiling in.
    StartFlag {
        /// Turns at the head's start, θ₀ = 2π·N (coil.start_turn).
        start_turn, "N", "--start-turn" => "coil.start_turn", coil.start_turn
    }
}

number_flag! {
    /// The turnaround circle.
    RadiusFlag {
        /// Turnaround circle radius in metres (turn.radius_m).
        radius, "M", "--radius" => "turn.radius_m", turn.radius_m
    }
}

number_flag! {
    /// The S-curve's two arcs.
    RatioFlag {
        /// First arc radius over second (turn.ratio).
        ratio, "K", "--ratio" => "turn.ratio", turn.ratio
    }
}

/// A route of any shape.
#[derive(Args, Clone, Debug, Default)]
pub struct RouteFlag {
    /// A route file laid over the configuration: its `[route]` replaces the configuration's,
    /// its other tables merge key by key. (The `--help` text is given as `help`, where
    /// clap shows `[route]` as written.)
    #[arg(
        long,
        value_name = "FILE",
        help_heading = "Input",
        help = "A route file laid over the configuration: its [route] replaces the configuration's, \
                its other tables ([dragon], ...) merge key by key, and stderr names what it gave; \
                without one, the contest route of question 4"
    )]
    pub route: Option<PathBuf>,
}

impl FlagGroup for RouteFlag {
    fn sources(&self, to: &mut Sources) {
        to.route.clone_from(&self.route);
    }
}

/// No flags of a subcommand's own.
impl FlagGroup for () {}

/// Where the configuration comes from and where results go, as `group`'s flags say.
pub fn sources_of(group: &dyn FlagGroup) -> Sources {
    let mut sources = Sources::default();
    group.sources(&mut sources);
    sources
}

/// A set of groups, a subcommand's flags: the groups' sources and keys, and the section its
/// `--pitch` and `--head-speed` write.
pub trait FlagSet: FlagGroup {
    /// Which section `--pitch` and `--head-speed` write.
    const MOTION: MotionKeys;
}

/// A set of groups, as one flattened struct: a [`FlagGroup`] of its groups, and a [`FlagSet`].
macro_rules! flag_set {
    ($(#[$doc:meta])* $name:ident ($motion:ident) { $($field:ident: $group:ty),* $(,)? }) => {
        $(#[$doc])*
        #[derive(Args, Clone, Debug, Default)]
        pub struct $name {
            $(
                #[allow(missing_docs)]
                #[command(flatten)]
                pub $field: $group,
            )*
        }

        impl FlagGroup for $name {
            fn sources(&self, to: &mut Sources) {
                $(self.$field.sources(to);)*
            }

            fn apply(&self, settings: &mut Settings) {
                $(self.$field.apply(settings);)*
            }
        }

        impl FlagSet for $name {
            const MOTION: MotionKeys = MotionKeys::$motion;
        }
    };
}

flag_set! {
    /// Questions 1 and 2: the coil in.
    CoilSet (Coil) { files: FileFlags, dragon: DragonFlags, motion: MotionFlags, start: StartFlag }
}

flag_set! {
    /// Question 3: the coil in to the turnaround circle.
    PitchSet (Coil) {
        files: FileFlags,
        dragon: DragonFlags,
        motion: MotionFlags,
        start: StartFlag,
        radius: RadiusFlag,
    }
}

flag_set! {
    /// Question 4: the turnaround.
    TurnSet (Turn) { files: FileFlags, dragon: DragonFlags, motion: MotionFlags, radius: RadiusFlag, ratio: RatioFlag }
}

flag_set! {
    /// Question 5 and the commands that follow any route.
    RouteSet (Turn) {
        files: FileFlags,
        dragon: DragonFlags,
        motion: MotionFlags,
        radius: RadiusFlag,
        ratio: RatioFlag,
        route: RouteFlag,
    }
}

flag_set! {
    /// `dragon fit`, whose `--benches` also takes `max`.
    FitSet (Turn) { files: FileFlags, route: RouteFlag }
}

flag_set! {
    /// Every question at once.
    AllQuestionsSet (Coil) {
        files: FileFlags,
        dragon: DragonFlags,
        motion: MotionFlags,
        start: StartFlag,
        radius: RadiusFlag,
        ratio: RatioFlag,
    }
}

flag_set! {
    /// Every setting: the maps and the explorer vary any of them.
    EverySet (Turn) {
        files: FileFlags,
        dragon: DragonFlags,
        motion: MotionFlags,
        start: StartFlag,
        radius: RadiusFlag,
        ratio: RatioFlag,
        route: RouteFlag,
    }
}
