//! Wire types: what requests and responses look like in JSON. Serde only.

pub mod animation;
pub mod clip;
pub mod easing;
pub mod fit;
pub mod gltf;
pub mod parse;
pub mod position;
pub mod request;
pub mod response;
pub mod vector;

pub use easing::EasingSpec;
pub use fit::{
    Corners, ErrorMeasure, FitPoint, FitRequest, FitResponse, FittedKey, Parameterize, Smoothing,
    SmoothingReport,
};
pub use gltf::GltfOptions;
pub use parse::{integer, present, present_integer};
pub use request::*;
pub use response::*;
pub use vector::Vector;
