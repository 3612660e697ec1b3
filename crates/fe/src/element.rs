//! Element matrices of the uniform Hermite-cubic beam element of length $h$: the shape
//! functions of the thesis' eqs. (6.10)-(6.13) and their exact element integrals, with
//! the bending stiffness of eq. (6.14) (its eq. 6.9 prints first derivatives, which would
//! be [`derivative_gram`]). The element is `gyrobeam_numerics`' one, re-exported here;
//! its closed forms are checked there against Gauss quadrature of the shape functions.

pub use gyrobeam_numerics::{
    bending_stiffness, consistent_mass, derivative_gram, shape_functions, ElementMatrix,
};
