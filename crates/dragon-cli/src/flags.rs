//! The configuration flags, in groups under their help headings. Each subcommand takes only
//! the groups that apply to it, so its `--help` lists no flag it would ignore; the groups
//! together fill one [`CommonArgs`].

use std::path::PathBuf;

use clap::Args;

use crate::common::CommonArgs;

/// One group of flags: it writes the values given into the common settings.
pub trait FlagGroup {
    /// Copy the flags given into `common`.
    fn apply(&self, common: &mut CommonArgs);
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
    fn apply(&self, common: &mut CommonArgs) {
        common.config.clone_from(&self.config);
        common.json = self.json;
        common.out.clone_from(&self.out);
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
    fn apply(&self, common: &mut CommonArgs) {
        common.benches = self.benches;
        common.width = self.width;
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
    fn apply(&self, common: &mut CommonArgs) {
        common.pitch = self.pitch;
        common.head_speed = self.head_speed;
    }
}

/// Where the head starts coiling in.
#[derive(Args, Clone, Debug, Default)]
pub struct StartFlag {
    /// Turns at the head's start, θ₀ = 2π·N (coil.start_turn).
    #[arg(
        long,
        allow_negative_numbers = true,
        value_name = "N",
        help_heading = "Coil and turn"
    )]
    pub start_turn: Option<f64>,
}

impl FlagGroup for StartFlag {
    fn apply(&self, common: &mut CommonArgs) {
        common.start_turn = self.start_turn;
    }
}

/// The turnaround circle.
#[derive(Args, Clone, Debug, Default)]
pub struct RadiusFlag {
    /// Turnaround circle radius in metres (turn.radius_m).
    #[arg(
        long,
        allow_negative_numbers = true,
        value_name = "M",
        help_heading = "Coil and turn"
    )]
    pub radius: Option<f64>,
}

impl FlagGroup for RadiusFlag {
    fn apply(&self, common: &mut CommonArgs) {
        common.radius = self.radius;
    }
}

/// The S-curve's two arcs.
#[derive(Args, Clone, Debug, Default)]
pub struct RatioFlag {
    /// First arc radius over second (turn.ratio).
    #[arg(
        long,
        allow_negative_numbers = true,
        value_name = "K",
        help_heading = "Coil and turn"
    )]
    pub ratio: Option<f64>,
}

impl FlagGroup for RatioFlag {
    fn apply(&self, common: &mut CommonArgs) {
        common.ratio = self.ratio;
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
    fn apply(&self, common: &mut CommonArgs) {
        common.route.clone_from(&self.route);
    }
}

/// A set of groups, as one flattened struct that fills the common settings.
macro_rules! flag_set {
    ($(#[$doc:meta])* $name:ident { $($field:ident: $group:ty),* $(,)? }) => {
        $(#[$doc])*
        #[derive(Args, Clone, Debug, Default)]
        pub struct $name {
            $(
                #[allow(missing_docs)]
                #[command(flatten)]
                pub $field: $group,
            )*
        }

        impl $name {
            /// The common settings these flags give.
            pub fn common(&self) -> CommonArgs {
                let mut common = CommonArgs::default();
                $(self.$field.apply(&mut common);)*
                common
            }
        }
    };
}

flag_set! {
    /// Questions 1 and 2: the coil in.
    CoilSet { files: FileFlags, dragon: DragonFlags, motion: MotionFlags, start: StartFlag }
}

flag_set! {
    /// Question 3: the coil in to the turnaround circle.
    PitchSet {
        files: FileFlags,
        dragon: DragonFlags,
        motion: MotionFlags,
        start: StartFlag,
        radius: RadiusFlag,
    }
}

flag_set! {
    /// Question 4: the turnaround.
    TurnSet { files: FileFlags, dragon: DragonFlags, motion: MotionFlags, radius: RadiusFlag, ratio: RatioFlag }
}

flag_set! {
    /// Question 5 and the commands that follow any route.
    RouteSet {
        files: FileFlags,
        dragon: DragonFlags,
        motion: MotionFlags,
        radius: RadiusFlag,
        ratio: RatioFlag,
        route: RouteFlag,
    }
}

flag_set! {
    /// Every question at once.
    AllQuestionsSet {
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
    EverySet {
        files: FileFlags,
        dragon: DragonFlags,
        motion: MotionFlags,
        start: StartFlag,
        radius: RadiusFlag,
        ratio: RatioFlag,
        route: RouteFlag,
    }
}
