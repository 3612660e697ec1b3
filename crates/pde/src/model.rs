//! Physical parameters of the beam and the rotor, in SI units, validated on construction.
//!
//! The JSON form of a [`Model`] is the project's model-file contract:
//!
//! ```json
//! {"beam": {"length_m": 10.0, "mass_per_length_kg_m": 15.0,
//!           "ei_in_plane_n_m2": 11820.0, "ei_out_of_plane_n_m2": 11820.0,
//!           "gj_n_m2": 25000.0, "polar_inertia_per_length_kg_m": 2.5},
//!  "rotor": {"mass_kg": 5.236, "spin_inertia_kg_m2": 0.2909,
//!            "transverse_inertia_kg_m2": 0.5818}}
//! ```

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use serde_json::Value;

use crate::PdeError;

/// The exact first nonzero root of the free-free beam equation $\cos x \cosh x = 1$,
/// $\beta_1 L = 4.730040744862704$ (high-precision value, Abramowitz & Stegun style tables;
/// reproduced by this crate's tests to 1e-15).
pub const FREE_FREE_BETA_L_1: f64 = 4.730_040_744_862_704;

/// The coefficient the thesis prints in eq. (5.69), $f_B = 3.563\sqrt{EI/(mL^4)}$.
///
/// The exact coefficient is $(\beta_1 L)^2 / 2\pi = 3.560\,81...$; the thesis' rounded
/// value is what makes its $EI = 11820$ N m^2 (eq. 5.70).
pub const THESIS_FREE_FREE_COEFFICIENT: f64 = 3.563;

/// A uniform Bernoulli-Euler beam with torsion (thesis section 5.2).
///
/// The beam lies along $z \in [0, L]$, free at $z = 0$; the rotor sits at $z = L$.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
#[schemars(rename = "ThesisBeam")]
pub struct Beam {
    /// Length $L$ \[m\].
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub length_m: f64,
    /// Mass per unit length $m$ [kg/m].
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub mass_per_length_kg_m: f64,
    /// Flexural rigidity $EI_1$ for bending in the plane of beam and rotor axis [N m^2].
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub ei_in_plane_n_m2: f64,
    /// Flexural rigidity $EI_2$ for bending out of that plane [N m^2].
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub ei_out_of_plane_n_m2: f64,
    /// Torsional stiffness $GJ$ [N m^2].
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub gj_n_m2: f64,
    /// Polar mass moment of inertia per unit length $I_P$ (eq. 5.10) [kg m].
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub polar_inertia_per_length_kg_m: f64,
}

/// An axisymmetric, balanced rotor at the beam tip, spin axis $\hat b_1$ normal to the beam.
///
/// All three values may be zero (no rotor).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
#[schemars(rename = "TipRotor")]
pub struct Rotor {
    /// Mass $M_R$ \[kg\].
    #[schemars(range(min = 0.0))]
    pub mass_kg: f64,
    /// Moment of inertia about the spin axis $I_S$ [kg m^2].
    #[schemars(range(min = 0.0))]
    pub spin_inertia_kg_m2: f64,
    /// Transverse moment of inertia $I_T$ about $\hat b_2$ and $\hat b_3$ [kg m^2].
    #[schemars(range(min = 0.0))]
    pub transverse_inertia_kg_m2: f64,
}

/// The complete continuum model: beam plus tip rotor.
///
/// A `Model` is valid by construction: its fields are private, and every way to make one
/// validates every parameter: [`Model::new`], [`Model::with_beam`] and
/// [`Model::with_rotor`] (from parts), [`Model::thesis`] (section 5.4), and
/// [`Model::from_json_str`] / deserialisation (the model-file contract, with field-named
/// errors). Read the parts with [`Model::beam`] and [`Model::rotor`].
///
/// Its JSON Schema ([`JsonSchema`], `gyrobeam model --schema`) is that of the file: both
/// keys required, no others; the ranges of [`Beam::validate`] and [`Rotor::validate`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
#[schemars(
    rename = "BeamModel",
    deny_unknown_fields,
    description = "The thesis' beam model (Canavin 1976, section 5.2): a uniform free-free beam along z in [0, L] with an axisymmetric rotor at its tip z = L, spin axis normal to the beam. SI units in the key names. Every beam value finite and > 0, every rotor value finite and >= 0; the bending scale sqrt(EI/m)/L^2 and the torsion scale sqrt(GJ/I_P)/L must lie in [1e-280, 1e280] rad/s."
)]
pub struct Model {
    /// The beam.
    pub(crate) beam: Beam,
    /// The rotor at the tip (all zero: no rotor).
    pub(crate) rotor: Rotor,
}

impl<'de> Deserialize<'de> for Model {
    /// Deserialises through [`Model::from_json_value`], so a model file read by any serde
    /// user is validated with the same field-named errors.
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let value = Value::deserialize(d)?;
        Model::from_json_value(&value).map_err(serde::de::Error::custom)
    }
}

const BEAM_FIELDS: [&str; 6] = [
    "length_m",
    "mass_per_length_kg_m",
    "ei_in_plane_n_m2",
    "ei_out_of_plane_n_m2",
    "gj_n_m2",
    "polar_inertia_per_length_kg_m",
];
const BEAM_EXPECTED: &str = "length_m, mass_per_length_kg_m, ei_in_plane_n_m2, ei_out_of_plane_n_m2, gj_n_m2, polar_inertia_per_length_kg_m";
const ROTOR_FIELDS: [&str; 3] = ["mass_kg", "spin_inertia_kg_m2", "transverse_inertia_kg_m2"];
const ROTOR_EXPECTED: &str = "mass_kg, spin_inertia_kg_m2, transverse_inertia_kg_m2";

fn positive(field: &str, value: f64) -> Result<(), PdeError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(PdeError::InvalidParameter {
            field: field.to_string(),
            value,
            requirement: "> 0",
        })
    }
}

fn non_negative(field: &str, value: f64) -> Result<(), PdeError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(PdeError::InvalidParameter {
            field: field.to_string(),
            value,
            requirement: ">= 0",
        })
    }
}

impl Beam {
    /// Checks every field: all must be finite and strictly positive.
    pub fn validate(&self) -> Result<(), PdeError> {
        positive("beam.length_m", self.length_m)?;
        positive("beam.mass_per_length_kg_m", self.mass_per_length_kg_m)?;
        positive("beam.ei_in_plane_n_m2", self.ei_in_plane_n_m2)?;
        positive("beam.ei_out_of_plane_n_m2", self.ei_out_of_plane_n_m2)?;
        positive("beam.gj_n_m2", self.gj_n_m2)?;
        positive(
            "beam.polar_inertia_per_length_kg_m",
            self.polar_inertia_per_length_kg_m,
        )
    }

    /// Beam mass $mL$ \[kg\].
    pub fn mass_kg(&self) -> f64 {
        self.mass_per_length_kg_m * self.length_m
    }
}

impl Rotor {
    /// Checks every field: finite and non-negative (a zero rotor is allowed).
    pub fn validate(&self) -> Result<(), PdeError> {
        non_negative("rotor.mass_kg", self.mass_kg)?;
        non_negative("rotor.spin_inertia_kg_m2", self.spin_inertia_kg_m2)?;
        non_negative(
            "rotor.transverse_inertia_kg_m2",
            self.transverse_inertia_kg_m2,
        )
    }

    /// A rotor with no mass and no inertia (the bare free-free beam).
    pub fn none() -> Self {
        Rotor {
            mass_kg: 0.0,
            spin_inertia_kg_m2: 0.0,
            transverse_inertia_kg_m2: 0.0,
        }
    }
}

impl Model {
    /// Builds a model after validating every parameter.
    ///
    /// ```
    /// use gyrobeam_pde::{Beam, Model, Rotor};
    /// let mut beam = *Model::thesis().beam();
    /// beam.gj_n_m2 = -1.0;
    /// let err = Model::new(beam, Rotor::none()).unwrap_err();
    /// assert_eq!(err.to_string(), "beam.gj_n_m2 must be > 0, got -1");
    /// ```
    pub fn new(beam: Beam, rotor: Rotor) -> Result<Self, PdeError> {
        beam.validate()?;
        rotor.validate()?;
        Ok(Model { beam, rotor })
    }

    /// The beam.
    pub fn beam(&self) -> &Beam {
        &self.beam
    }

    /// The rotor at $z = L$.
    pub fn rotor(&self) -> &Rotor {
        &self.rotor
    }

    /// The same rotor on another beam, validated.
    ///
    /// ```
    /// use gyrobeam_pde::Model;
    /// let m = Model::thesis();
    /// let short = m.with_beam(gyrobeam_pde::Beam { length_m: 5.0, ..*m.beam() }).unwrap();
    /// assert_eq!(short.beam().length_m, 5.0);
    /// ```
    pub fn with_beam(self, beam: Beam) -> Result<Self, PdeError> {
        Model::new(beam, self.rotor)
    }

    /// The same beam with another rotor, validated.
    pub fn with_rotor(self, rotor: Rotor) -> Result<Self, PdeError> {
        Model::new(self.beam, rotor)
    }

    /// The thesis' section 5.4 example: $L = 10$ m, 150 kg beam, $EI = 11820$ N m^2 in both
    /// planes, $GJ = 25000$ N m^2, $I_P = 2.5$ kg m, rotor 5.236 kg with $I_S = 0.2909$ kg m^2
    /// and $I_T = 0.5818$ kg m^2 (eq. 5.70 and the text after it).
    pub fn thesis() -> Self {
        Model {
            beam: Beam {
                length_m: 10.0,
                mass_per_length_kg_m: 15.0,
                ei_in_plane_n_m2: 11820.0,
                ei_out_of_plane_n_m2: 11820.0,
                gj_n_m2: 25000.0,
                polar_inertia_per_length_kg_m: 2.5,
            },
            rotor: Rotor {
                mass_kg: 5.236,
                spin_inertia_kg_m2: 0.2909,
                transverse_inertia_kg_m2: 0.5818,
            },
        }
    }

    /// Parses the model-file contract (see the module docs).
    ///
    /// Errors name the offending field with its dotted path, and malformed JSON reports
    /// its line and column:
    ///
    /// ```
    /// use gyrobeam_pde::Model;
    /// let err = Model::from_json_str(r#"{"beam": {"length_m": 1}}"#).unwrap_err();
    /// assert_eq!(err.to_string(), "beam.mass_per_length_kg_m is missing");
    /// ```
    pub fn from_json_str(text: &str) -> Result<Self, PdeError> {
        if let Some(field) = gyrobeam_numerics::duplicate_key(text) {
            return Err(PdeError::DuplicateKey { field });
        }
        let value: Value = serde_json::from_str(text).map_err(|e| {
            // A literal JSON cannot hold (1e309, NaN, Infinity) is named by its field.
            match literal_at(text, e.line(), e.column()) {
                Some((field, found)) => PdeError::NotANumber { field, found },
                None => PdeError::Json {
                    line: e.line(),
                    column: e.column(),
                    message: strip_position(&e.to_string()),
                },
            }
        })?;
        Self::from_json_value(&value)
    }

    /// Parses an already-decoded JSON value; see [`Model::from_json_str`].
    pub fn from_json_value(value: &Value) -> Result<Self, PdeError> {
        let top = object(value, "model")?;
        for key in top.keys() {
            if key != "beam" && key != "rotor" {
                return Err(PdeError::UnknownField {
                    field: key.clone(),
                    expected: "beam, rotor",
                });
            }
        }
        let beam_v = top.get("beam").ok_or(PdeError::MissingField {
            field: "beam".into(),
        })?;
        let b = read_fields::<6>(beam_v, "beam", &BEAM_FIELDS, BEAM_EXPECTED)?;
        let rotor_v = top.get("rotor").ok_or(PdeError::MissingField {
            field: "rotor".into(),
        })?;
        let r = read_fields::<3>(rotor_v, "rotor", &ROTOR_FIELDS, ROTOR_EXPECTED)?;
        Model::new(
            Beam {
                length_m: b[0],
                mass_per_length_kg_m: b[1],
                ei_in_plane_n_m2: b[2],
                ei_out_of_plane_n_m2: b[3],
                gj_n_m2: b[4],
                polar_inertia_per_length_kg_m: b[5],
            },
            Rotor {
                mass_kg: r[0],
                spin_inertia_kg_m2: r[1],
                transverse_inertia_kg_m2: r[2],
            },
        )
    }

    /// The model as pretty-printed JSON in the model-file contract.
    pub fn to_json_pretty(&self) -> String {
        serde_json::to_string_pretty(self).expect("plain struct of f64 always serialises")
    }

    /// Total mass $mL + M_R$ \[kg\].
    pub fn total_mass_kg(&self) -> f64 {
        self.beam.mass_kg() + self.rotor.mass_kg
    }

    /// Distance of the system centre of mass from the free end $z = 0$ \[m\].
    pub fn centre_of_mass_m(&self) -> f64 {
        let l = self.beam.length_m;
        (self.beam.mass_kg() * 0.5 * l + self.rotor.mass_kg * l) / self.total_mass_kg()
    }

    /// Rigid-body moment of inertia about the axis $\hat b_2$ through the system centre of
    /// mass (in-plane rotation): $mL^3/12 + mL(L/2 - z_c)^2 + M_R (L - z_c)^2 + I_T$ [kg m^2].
    pub fn bending_rigid_inertia_kg_m2(&self) -> f64 {
        let l = self.beam.length_m;
        let zc = self.centre_of_mass_m();
        let mb = self.beam.mass_kg();
        mb * l * l / 12.0
            + mb * (0.5 * l - zc).powi(2)
            + self.rotor.mass_kg * (l - zc).powi(2)
            + self.rotor.transverse_inertia_kg_m2
    }

    /// Rigid-body moment of inertia about the beam axis $\hat b_3$: $I_P L + I_T$ [kg m^2].
    pub fn torsion_rigid_inertia_kg_m2(&self) -> f64 {
        self.beam.polar_inertia_per_length_kg_m * self.beam.length_m
            + self.rotor.transverse_inertia_kg_m2
    }

    /// The rigid-body nutation frequency $\omega = I_S |\Omega| / \sqrt{J_2 J_3}$ [rad/s]: the
    /// low-spin asymptote of mode 1 (beam taken rigid), with $J_2$, $J_3$ from
    /// [`Model::bending_rigid_inertia_kg_m2`] and [`Model::torsion_rigid_inertia_kg_m2`].
    pub fn rigid_nutation_rad_s(&self, spin_rad_s: f64) -> f64 {
        self.rotor.spin_inertia_kg_m2 * spin_rad_s.abs()
            / (self.bending_rigid_inertia_kg_m2() * self.torsion_rigid_inertia_kg_m2()).sqrt()
    }
}

/// The dotted key path and the literal of the value in which a JSON parse error at
/// (`line`, `column`) (1-based) lies, when it lies in the value of a key.
fn literal_at(text: &str, line: usize, column: usize) -> Option<(String, String)> {
    let line_start: usize = text
        .split_inclusive('\n')
        .take(line.saturating_sub(1))
        .map(str::len)
        .sum();
    let offset = (line_start + column.saturating_sub(1)).min(text.len());
    let bytes = text.as_bytes();
    // Keys of the enclosing objects; the last is the key whose value is being read.
    let mut path: Vec<Option<String>> = Vec::new();
    let mut last_string = String::new();
    let mut value_start = None;
    let mut i = 0;
    while i < offset {
        match bytes[i] {
            b'"' => {
                let start = i + 1;
                i += 1;
                while i < bytes.len() && bytes[i] != b'"' {
                    i += if bytes[i] == b'\\' { 2 } else { 1 };
                }
                last_string = text.get(start..i.min(text.len()))?.to_string();
            }
            b'{' | b'[' => path.push(None),
            b'}' | b']' => {
                path.pop();
            }
            b':' => {
                if let Some(top) = path.last_mut() {
                    *top = Some(std::mem::take(&mut last_string));
                }
                value_start = Some(i + 1);
            }
            b',' => {
                if let Some(top) = path.last_mut() {
                    *top = None;
                }
            }
            _ => {}
        }
        i += 1;
    }
    let keys: Vec<&str> = path.iter().map(|k| k.as_deref()).collect::<Option<_>>()?;
    if keys.is_empty() {
        return None;
    }
    let start = value_start?;
    let rest = text.get(start..)?.trim_start();
    let found: String = rest
        .chars()
        .take_while(|c| !matches!(c, ',' | '}' | ']' | '\n') && !c.is_whitespace())
        .take(40)
        .collect();
    Some((keys.join("."), found))
}

impl Default for Model {
    /// The thesis' section 5.4 model.
    fn default() -> Self {
        Model::thesis()
    }
}

fn strip_position(message: &str) -> String {
    match message.rfind(" at line ") {
        Some(i) => message[..i].to_string(),
        None => message.to_string(),
    }
}

fn object<'a>(
    value: &'a Value,
    path: &str,
) -> Result<&'a serde_json::Map<String, Value>, PdeError> {
    value.as_object().ok_or_else(|| PdeError::NotANumber {
        field: path.to_string(),
        found: format!("{value} (expected an object)"),
    })
}

fn read_fields<const N: usize>(
    value: &Value,
    path: &str,
    names: &[&str; N],
    expected: &'static str,
) -> Result<[f64; N], PdeError> {
    let map = object(value, path)?;
    for key in map.keys() {
        if !names.contains(&key.as_str()) {
            return Err(PdeError::UnknownField {
                field: format!("{path}.{key}"),
                expected,
            });
        }
    }
    let mut out = [0.0; N];
    for (slot, name) in out.iter_mut().zip(names) {
        let field = format!("{path}.{name}");
        let v = map.get(*name).ok_or_else(|| PdeError::MissingField {
            field: field.clone(),
        })?;
        *slot = v.as_f64().ok_or_else(|| PdeError::NotANumber {
            field,
            found: v.to_string(),
        })?;
    }
    Ok(out)
}

/// Which free-free coefficient to use when deriving stiffness from target frequencies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FreeFreeCoefficient {
    /// The thesis' rounded 3.563 of eq. (5.69): reproduces its $EI = 11820$ N m^2.
    Thesis,
    /// The exact $(\beta_1 L)^2/2\pi$ with $\beta_1 L = 4.730040745$: gives $EI = 11830.4$ N m^2
    /// for the thesis' targets, so the thesis' beam actually has $f_B = 0.99956$ Hz.
    Exact,
}

impl FreeFreeCoefficient {
    /// The coefficient $c$ in $f_B = c \sqrt{EI/(mL^4)}$.
    pub fn value(self) -> f64 {
        match self {
            FreeFreeCoefficient::Thesis => THESIS_FREE_FREE_COEFFICIENT,
            FreeFreeCoefficient::Exact => {
                FREE_FREE_BETA_L_1 * FREE_FREE_BETA_L_1 / (2.0 * std::f64::consts::PI)
            }
        }
    }
}

/// Flexural rigidity [N m^2] that gives a uniform free-free beam of length `length_m` and
/// mass per length `mass_per_length_kg_m` the fundamental bending frequency
/// `frequency_hz`: inverse of eq. (5.69), $EI = (f_B/c)^2 m L^4$.
///
/// ```
/// use gyrobeam_pde::{flexural_rigidity_for_frequency, FreeFreeCoefficient};
/// let ei = flexural_rigidity_for_frequency(1.0, 10.0, 15.0, FreeFreeCoefficient::Thesis);
/// assert!((ei - 11815.7).abs() < 0.1); // the thesis rounds this to 11820
/// ```
pub fn flexural_rigidity_for_frequency(
    frequency_hz: f64,
    length_m: f64,
    mass_per_length_kg_m: f64,
    coefficient: FreeFreeCoefficient,
) -> f64 {
    let c = coefficient.value();
    (frequency_hz / c).powi(2) * mass_per_length_kg_m * length_m.powi(4)
}

/// Torsional stiffness [N m^2] that gives a uniform free-free shaft the fundamental torsion
/// frequency `frequency_hz`: inverse of eq. (5.69), $f_T = \frac{1}{2L}\sqrt{GJ/I_P}$, so
/// $GJ = (2 L f_T)^2 I_P$.
///
/// ```
/// use gyrobeam_pde::torsional_stiffness_for_frequency;
/// assert_eq!(torsional_stiffness_for_frequency(5.0, 10.0, 2.5), 25000.0);
/// ```
pub fn torsional_stiffness_for_frequency(
    frequency_hz: f64,
    length_m: f64,
    polar_inertia_per_length_kg_m: f64,
) -> f64 {
    (2.0 * length_m * frequency_hz).powi(2) * polar_inertia_per_length_kg_m
}
