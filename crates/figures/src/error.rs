//! The error of figure building: every variant names the figure, causes kept.

/// Errors of computing or drawing a figure.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FiguresError {
    /// A figure name that is not in the catalogue.
    #[error("unknown figure {name:?} (known: {known})")]
    UnknownFigure {
        /// The name given.
        name: String,
        /// Comma-separated known names.
        known: String,
    },
    /// The data of a figure lack something the layout needs.
    #[error("figure {figure}: {message}")]
    Data {
        /// Figure name.
        figure: String,
        /// What is missing.
        message: String,
    },
    /// From the continuum model.
    #[error("figure {figure}: {source}")]
    Pde {
        /// Figure name.
        figure: String,
        /// The model's error.
        source: gyrobeam_pde::PdeError,
    },
    /// From the closed-form root finder.
    #[error("figure {figure}: {source}")]
    Campbell {
        /// Figure name.
        figure: String,
        /// The root finder's error.
        source: gyrobeam_campbell::CampbellError,
    },
    /// From the floating-frame computations of Chapters 2-3.
    #[error("figure {figure}: {source}")]
    Frames {
        /// Figure name.
        figure: String,
        /// The frames crate's error.
        source: gyrobeam_frames::FramesError,
    },
    /// From the finite-element models.
    #[error("figure {figure}: {source}")]
    Fe {
        /// Figure name.
        figure: String,
        /// The finite-element crate's error.
        source: gyrobeam_fe::FeError,
    },
    /// From the finite-element model of a structure.
    #[error("figure {figure}: {source}")]
    Structure {
        /// Figure name.
        figure: String,
        /// The structure crate's error.
        source: gyrobeam_structure::StructureError,
    },
    /// From the exact (dynamic-stiffness) method of a structure.
    #[error("figure {figure}: {source}")]
    Exact {
        /// Figure name.
        figure: String,
        /// The exact method's error.
        source: gyrobeam_exact::ExactError,
    },
    /// From the forced-response computations of a structure.
    #[error("figure {figure}: {source}")]
    Response {
        /// Figure name.
        figure: String,
        /// The response crate's error.
        source: gyrobeam_response::ResponseError,
    },
    /// From drawing or writing the files.
    #[error(transparent)]
    Plot(#[from] gyrobeam_plot::PlotError),
}

/// Wraps a continuum-model error with the figure's name.
pub(crate) fn pde(figure: &str) -> impl Fn(gyrobeam_pde::PdeError) -> FiguresError + '_ {
    move |source| FiguresError::Pde {
        figure: figure.to_string(),
        source,
    }
}

/// Wraps a root-finder error with the figure's name.
pub(crate) fn campbell(
    figure: &str,
) -> impl Fn(gyrobeam_campbell::CampbellError) -> FiguresError + '_ {
    move |source| FiguresError::Campbell {
        figure: figure.to_string(),
        source,
    }
}

/// Wraps a frames error with the figure's name.
pub(crate) fn frames(figure: &str) -> impl Fn(gyrobeam_frames::FramesError) -> FiguresError + '_ {
    move |source| FiguresError::Frames {
        figure: figure.to_string(),
        source,
    }
}

/// Wraps a finite-element error with the figure's name.
pub(crate) fn fe(figure: &str) -> impl Fn(gyrobeam_fe::FeError) -> FiguresError + '_ {
    move |source| FiguresError::Fe {
        figure: figure.to_string(),
        source,
    }
}
