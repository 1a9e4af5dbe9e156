//! What the tool prints when it cannot do what was asked (exit code 1): one line saying
//! what is wrong, then what to do. Library errors already say both in one sentence; the
//! tool adds the command-line way out where it knows one.

use std::fmt;

/// A model or numerical error, as shown on stderr.
#[derive(Debug)]
pub struct Failure {
    /// What is wrong (the library's message, or the tool's own).
    what: String,
    /// What to do, in command-line terms, when there is more to say than `what` says.
    todo: Option<String>,
    /// Whether the cause is a closed stdout (`| head`), which is not a failure to report.
    broken_pipe: bool,
}

/// The result of a subcommand.
pub type Outcome<T = ()> = Result<T, Failure>;

impl Failure {
    /// A failure with its message and what to do about it.
    pub fn new(what: impl Into<String>, todo: impl Into<String>) -> Self {
        Self {
            what: what.into(),
            todo: Some(todo.into()),
            broken_pipe: false,
        }
    }

    /// The same failure with `todo` as what to do (replacing any earlier advice).
    pub fn todo(mut self, todo: impl Into<String>) -> Self {
        self.todo = Some(todo.into());
        self
    }

    /// The same failure with `todo` as what to do, unless it says what to do already.
    pub fn or_todo(mut self, todo: impl FnOnce() -> String) -> Self {
        self.todo.get_or_insert_with(todo);
        self
    }

    /// Whether stdout was closed by its reader, so the tool should stop quietly.
    pub fn is_broken_pipe(&self) -> bool {
        self.broken_pipe
    }
}

impl From<resonance::Error> for Failure {
    fn from(error: resonance::Error) -> Self {
        Self {
            broken_pipe: is_broken_pipe(&error),
            what: error.to_string(),
            todo: None,
        }
    }
}

/// Whether `error` or one of its causes is a broken pipe.
fn is_broken_pipe(error: &(dyn std::error::Error + 'static)) -> bool {
    let mut cause = Some(error);
    while let Some(e) = cause {
        if let Some(io) = e.downcast_ref::<std::io::Error>()
            && io.kind() == std::io::ErrorKind::BrokenPipe
        {
            return true;
        }
        if let Some(csv) = e.downcast_ref::<csv::Error>()
            && let csv::ErrorKind::Io(io) = csv.kind()
        {
            return io.kind() == std::io::ErrorKind::BrokenPipe;
        }
        cause = e.source();
    }
    false
}

impl From<std::io::Error> for Failure {
    fn from(error: std::io::Error) -> Self {
        Self {
            broken_pipe: error.kind() == std::io::ErrorKind::BrokenPipe,
            what: format!("could not write the output: {error}"),
            todo: Some("check that the folder exists and can be written to".to_string()),
        }
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "error: {}", self.what)?;
        if let Some(todo) = &self.todo {
            write!(f, "\n{todo}")?;
        }
        Ok(())
    }
}
