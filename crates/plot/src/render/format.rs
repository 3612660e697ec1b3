//! The output formats.

use crate::error::PlotError;

/// An output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Format {
    /// Scalable vector graphics (text kept as text).
    Svg,
    /// Portable network graphics, 8-bit RGB.
    Png,
}

impl Format {
    /// Both formats, SVG first.
    pub const ALL: [Format; 2] = [Format::Svg, Format::Png];

    /// The file extension, `"svg"` or `"png"`.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Svg => "svg",
            Format::Png => "png",
        }
    }

    /// Parses `"svg"` or `"png"` (case-insensitive).
    pub fn parse(name: &str) -> Result<Self, PlotError> {
        match name.trim().to_ascii_lowercase().as_str() {
            "svg" => Ok(Format::Svg),
            "png" => Ok(Format::Png),
            _ => Err(PlotError::UnknownFormat {
                name: name.to_string(),
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_parse() {
        assert_eq!(Format::parse("SVG").unwrap(), Format::Svg);
        assert!(matches!(
            Format::parse("jpg"),
            Err(PlotError::UnknownFormat { .. })
        ));
    }
}
