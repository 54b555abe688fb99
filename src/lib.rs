//! inbetween: a keyframe interpolation service.
//!
//! - [`error`], [`limits`]: the domain's errors and a request's limits, shared
//!   by every layer.
//! - [`curve`]: the mathematics, usable without a server.
//! - [`api`]: the JSON wire types.
//! - [`method`]: every interpolation method, one file each, and their registry.
//! - [`compute`]: a request served without HTTP (validation, sampling).
//! - [`http`]: routes, middleware and error responses.
//! - [`server`]: binding, serving and draining.
//! - [`cli`]: one request answered on the command line, through the same
//!   application.
//! - [`log_writer`]: the log's lines, written off the request's thread.

// The numeric kernels index several parallel arrays (coordinates, control
// points, knots) by one index; range loops say that more plainly than zips.
#![allow(clippy::needless_range_loop)]

pub mod api;
pub mod cli;
pub mod compute;
pub mod config;
pub mod curve;
pub mod error;
pub mod http;
pub mod limits;
pub mod log_writer;
pub mod method;
pub mod openapi;
pub mod schema;
pub mod server;

pub use config::Config;
pub use error::Error;
