//! An answer told to people: plain text for a terminal, or Markdown for `summary.md`, with a
//! title and a one-line headline. Each answer's report lives beside the answer, so that a
//! front end only prints it.

/// How a report is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Form {
    /// Aligned plain text, for a terminal.
    Text,
    /// Markdown, for `summary.md`.
    Markdown,
}

/// An answer that people read.
pub trait Report {
    /// The title of its section in `summary.md` ("Question 2: termination").
    fn title(&self) -> String;

    /// The answer in one line, for the compact summary.
    fn headline(&self) -> String;

    /// The whole answer in `form`.
    fn report(&self, form: Form) -> String;
}
