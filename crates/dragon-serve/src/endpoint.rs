//! The API's endpoints, one enum: their names under `/api/`, and the class each is answered
//! in. Fast answers (a formation, the page's small helpers) take milliseconds; slow ones (the
//! question documents, a first contact, the workbooks) may take seconds, and are computed
//! apart, under a deadline, once for identical in-flight requests.

use dragon_answers::Asked;

/// One `POST /api/<name>` endpoint.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Endpoint {
    /// Formations at the requested times with their closest pair and contacts.
    Formation,
    /// The route to draw and the span to play.
    Motion,
    /// The first contact to mark.
    FirstContact,
    /// The route itself, for the designer's live preview.
    Route,
    /// A question's document, `dragon <name> --json` without `files`: every question the
    /// answers layer has a document for, under its own name.
    Document(Asked),
    /// The largest size of a figure that fits the configuration's hall (`dragon fit`).
    Fit,
    /// The result workbooks.
    Workbook,
    /// The floor plan's PDF.
    FloorPlan,
    /// A configuration file's text as JSON tables.
    ParseToml,
    /// The configuration the page starts from.
    InitialConfig,
    /// The example routes.
    Examples,
}

/// How long an endpoint's answers take, which sets where they are computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Class {
    /// Milliseconds: answered at once.
    Fast,
    /// Up to seconds: computed apart, under a deadline.
    Slow,
}

impl Endpoint {
    /// Every endpoint, in the order the "no such endpoint" message lists them: the page's
    /// four, every question document of the answers layer, the fit, then the helpers.
    pub fn all() -> Vec<Endpoint> {
        let mut all = vec![
            Self::Formation,
            Self::Motion,
            Self::FirstContact,
            Self::Route,
        ];
        all.extend(Asked::ALL.map(Self::Document));
        all.extend([
            Self::Fit,
            Self::Workbook,
            Self::FloorPlan,
            Self::ParseToml,
            Self::InitialConfig,
            Self::Examples,
        ]);
        all
    }

    /// Its name under `/api/`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Formation => "formation",
            Self::Motion => "motion",
            Self::FirstContact => "first-contact",
            Self::Route => "route",
            Self::Document(asked) => asked.name(),
            Self::Fit => "fit",
            Self::Workbook => "workbook",
            Self::FloorPlan => "floor-plan",
            Self::ParseToml => "parse-toml",
            Self::InitialConfig => "initial-config",
            Self::Examples => "examples",
        }
    }

    /// The endpoint of this name.
    pub fn parse(name: &str) -> Option<Self> {
        Self::all().into_iter().find(|e| e.name() == name)
    }

    /// Whether it answers with the document of the CLI subcommand of its name.
    pub fn is_document(self) -> bool {
        matches!(self, Self::Document(_))
    }

    /// Its class.
    pub fn class(self) -> Class {
        if self.is_document()
            || matches!(
                self,
                Self::FirstContact | Self::Fit | Self::Workbook | Self::FloorPlan
            )
        {
            Class::Slow
        } else {
            Class::Fast
        }
    }

    /// Its class for this request: the route preview is fast unless the request's
    /// configuration has a `[venue]`, whose check places the dragon over the whole span (the
    /// slow class's deadline then stops it as it stops `perform`).
    pub fn class_of(self, request: &serde_json::Value) -> Class {
        let venue = request
            .get("config")
            .and_then(|c| c.get("venue"))
            .is_some_and(|v| !v.is_null());
        if self == Self::Route && venue {
            Class::Slow
        } else {
            self.class()
        }
    }

    /// The names of all, comma-separated, for messages.
    pub fn list() -> String {
        Self::all()
            .into_iter()
            .map(Self::name)
            .collect::<Vec<_>>()
            .join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse_back_and_the_list_is_the_published_one() {
        for e in Endpoint::all() {
            assert_eq!(Endpoint::parse(e.name()), Some(e));
        }
        assert_eq!(Endpoint::parse("nope"), None);
        assert_eq!(
            Endpoint::list(),
            "formation, motion, first-contact, route, coil, collide, min-pitch, turn, max-speed, perform, tempo, fit, workbook, floor-plan, parse-toml, initial-config, examples"
        );
        assert_eq!(Endpoint::Formation.class(), Class::Fast);
        assert_eq!(Endpoint::Workbook.class(), Class::Slow);
        assert_eq!(Endpoint::Route.class(), Class::Fast);
        let hall = serde_json::json!({ "config": { "venue": { "width_m": 24.0 } } });
        assert_eq!(Endpoint::Route.class_of(&hall), Class::Slow);
        assert_eq!(
            Endpoint::Route.class_of(&serde_json::json!({})),
            Class::Fast
        );
        assert_eq!(Endpoint::FloorPlan.class(), Class::Slow);
        assert_eq!(Endpoint::Fit.class(), Class::Slow);
    }
}
