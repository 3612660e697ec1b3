//! The error type of the structure crate, and [`Param`]: the request parameter an error
//! names, typed, so that each front end renders it its own way (the command line `--modes`,
//! Python `modes`); no library message spells a front end's flag.

/// A parameter of a request (not a model-file field): what an error about a request names.
///
/// Its `Display` is the library's (and the Python package's) name, e.g. `modes`,
/// `rayleigh_alpha`, `los[2]`; the command line renders it as its flag (`--modes`,
/// `--rayleigh-alpha`, `--los[2]`) with [`ParamError::render`].
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum Param {
    /// The driven parts' speed or speeds \[rad/s\].
    Spin,
    /// Modes listed (Campbell, shapes) or, in the response analyses, elastic modes kept.
    Modes,
    /// Frozen modes kept in the reduced finite-element problem.
    Keep,
    /// The spinning part or parts a speed drives.
    Rotor,
    /// The solver (`exact` or `fe`).
    Method,
    /// Shape samples along each member.
    Points,
    /// Excitation orders of a critical-speed search.
    Orders,
    /// Branches of a critical-speed search.
    Branches,
    /// A frequency grid \[Hz\].
    Freq,
    /// Named inputs (loads) of a transfer function or state-space model.
    Inputs,
    /// Named outputs of a transfer function or state-space model.
    Outputs,
    /// Elements of the beam's finite-element model.
    Elements,
    /// The modal damping ratio.
    Damping,
    /// The Rayleigh mass coefficient \[1/s\].
    RayleighAlpha,
    /// The Rayleigh stiffness coefficient \[s\].
    RayleighBeta,
    /// The `k`-th line of sight given with the request (0-based).
    LineOfSight(usize),
    /// The `k`-th wheel harmonic given with the request (0-based).
    Harmonic(usize),
    /// The wheel's static imbalance \[kg m\].
    StaticImbalance,
    /// The wheel's dynamic imbalance \[kg m^2\].
    DynamicImbalance,
    /// The wheel disturbance as a whole.
    Disturbance,
    /// A rotor's speed profile of a time simulation.
    Profile,
    /// A CMG's gimbal-rate command of a time simulation.
    GimbalRate,
    /// The end time of a simulation \[s\].
    Duration,
    /// The time step of a simulation \[s\].
    Step,
    /// Every how many steps a simulation reports.
    Every,
    /// A simulation's work limit (steps x coordinates).
    MaxWork,
    /// The direct (dense) solve instead of modal superposition.
    Direct,
    /// The model file as a whole.
    Config,
    /// Two parameters whose product sets the work (`spin/modes`).
    Both(Box<Param>, Box<Param>),
    /// A name given by the caller as it is shown (a model-file field, a test's label).
    Field(String),
}

impl Param {
    /// Two parameters together (`spin/modes`).
    pub fn both(a: Param, b: Param) -> Param {
        Param::Both(Box::new(a), Box::new(b))
    }

    /// The library's name of a parameter that is not [`Param::Both`] or [`Param::Field`]
    /// (snake case, as the Python package's arguments).
    fn name(&self) -> String {
        match self {
            Param::Spin => "spin".into(),
            Param::Modes => "modes".into(),
            Param::Keep => "keep".into(),
            Param::Rotor => "rotor".into(),
            Param::Method => "method".into(),
            Param::Points => "points".into(),
            Param::Orders => "orders".into(),
            Param::Branches => "branches".into(),
            Param::Freq => "freq".into(),
            Param::Inputs => "inputs".into(),
            Param::Outputs => "outputs".into(),
            Param::Elements => "elements".into(),
            Param::Damping => "damping".into(),
            Param::RayleighAlpha => "rayleigh_alpha".into(),
            Param::RayleighBeta => "rayleigh_beta".into(),
            Param::LineOfSight(k) => format!("los[{k}]"),
            Param::Harmonic(k) => format!("harmonic[{k}]"),
            Param::StaticImbalance => "static_imbalance".into(),
            Param::DynamicImbalance => "dynamic_imbalance".into(),
            Param::Disturbance => "disturbance".into(),
            Param::Profile => "profile".into(),
            Param::GimbalRate => "gimbal_rate".into(),
            Param::Duration => "duration".into(),
            Param::Step => "dt".into(),
            Param::Every => "every".into(),
            Param::MaxWork => "max_work".into(),
            Param::Direct => "direct".into(),
            Param::Config => "config".into(),
            Param::Both(a, b) => format!("{a}/{b}"),
            Param::Field(f) => f.clone(),
        }
    }

    /// This parameter rendered by `name` (which sees only single parameters: a
    /// [`Param::Both`] is rendered part by part, joined with `/`).
    pub fn render(&self, name: &dyn Fn(&Param) -> String) -> String {
        match self {
            Param::Both(a, b) => format!("{}/{}", a.render(name), b.render(name)),
            Param::Field(f) => f.clone(),
            p => name(p),
        }
    }
}

impl std::fmt::Display for Param {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.name())
    }
}

impl From<&str> for Param {
    /// A caller's own name, shown as given ([`Param::Field`]).
    fn from(s: &str) -> Self {
        Param::Field(s.to_string())
    }
}

impl From<String> for Param {
    /// A caller's own name, shown as given ([`Param::Field`]).
    fn from(s: String) -> Self {
        Param::Field(s)
    }
}

/// An error whose one-line message starts with the [`Param`] it is about: a front end
/// renders that name its own way and keeps the rest of the message.
pub trait ParamError: std::error::Error {
    /// The parameter the message starts with, if any.
    fn param(&self) -> Option<&Param>;

    /// The message with its leading parameter rendered by `name` (the `Display` form with
    /// the library's name when there is none).
    fn render(&self, name: &dyn Fn(&Param) -> String) -> String {
        render_leading(self.to_string(), self.param(), name)
    }
}

/// `text` with its leading `param` (in the library's name) rendered by `name`; `text`
/// itself if it does not start with it.
pub fn render_leading(
    text: String,
    param: Option<&Param>,
    name: &dyn Fn(&Param) -> String,
) -> String {
    match param {
        Some(p) => match text.strip_prefix(&p.to_string()) {
            Some(rest) => format!("{}{rest}", p.render(name)),
            None => text,
        },
        None => text,
    }
}

/// Everything that can go wrong when reading, validating or solving a structure model.
///
/// The `Display` form is one line that starts with the dotted path of the offending field,
/// e.g. `beams[2].section_y: parallel to the beam axis`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum StructureError {
    /// The text is not JSON.
    #[error("line {line} column {column}: {message}")]
    Json {
        /// Line of the error (1-based).
        line: usize,
        /// Column of the error (1-based).
        column: usize,
        /// The parser's description.
        message: String,
    },
    /// A field of the model file is invalid.
    #[error("{field}: {reason}")]
    Invalid {
        /// Dotted path of the field, e.g. `beams[2].section_y`.
        field: String,
        /// What is wrong with it.
        reason: String,
    },
    /// A file the model points at could not be read.
    #[error("{field}: {path}: {message}")]
    Io {
        /// The model key or request parameter that names the file.
        field: Param,
        /// The file.
        path: String,
        /// The operating system's description.
        message: String,
    },
    /// A solver option or request is invalid (not a model field).
    #[error("{param}: {reason}")]
    Request {
        /// The parameter.
        param: Param,
        /// What is wrong with it.
        reason: String,
    },
    /// A numerical step failed (a matrix that must be positive definite is not, ...).
    #[error("{what}: {reason}")]
    Numerical {
        /// The step.
        what: String,
        /// What happened.
        reason: String,
    },
}

impl ParamError for StructureError {
    fn param(&self) -> Option<&Param> {
        match self {
            StructureError::Request { param, .. } | StructureError::Io { field: param, .. } => {
                Some(param)
            }
            _ => None,
        }
    }
}

impl StructureError {
    /// A refused request parameter.
    pub fn request(param: Param, reason: impl Into<String>) -> Self {
        StructureError::Request {
            param,
            reason: reason.into(),
        }
    }

    /// An invalid field.
    pub(crate) fn invalid(field: impl Into<String>, reason: impl Into<String>) -> Self {
        StructureError::Invalid {
            field: field.into(),
            reason: reason.into(),
        }
    }

    /// The same error with `parent.` before its field path (an error of a nested list).
    pub(crate) fn under(self, parent: &str) -> Self {
        match self {
            StructureError::Invalid { field, reason } => StructureError::Invalid {
                field: format!("{parent}.{field}"),
                reason,
            },
            other => other,
        }
    }
}
