//! Wire types: what requests and responses look like in JSON. Serde only.

pub mod animation;
pub mod parse;
pub mod request;
pub mod response;
pub mod vector;

pub use request::*;
pub use response::*;
pub use vector::Vector;
