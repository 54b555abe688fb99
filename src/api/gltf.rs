//! The `gltf` options of a request, and their ranges.

use schemars::JsonSchema;
use serde::Deserialize;

use super::parse::present;
use crate::error::Error;

/// How a glTF answer (`Accept: model/gltf+json` or `model/gltf-binary`) is
/// made. The curve animates one node: a `translation` channel (and on
/// `/v1/camera-path` a `rotation` channel, a perspective camera and its
/// `yfov` through `KHR_animation_pointer`).
#[derive(Debug, Clone, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, expecting = "a gltf object")]
pub struct GltfOptions {
    /// The node's name (default `curve`, or `camera` for a camera path).
    #[serde(default, deserialize_with = "present")]
    #[schemars(length(max = 256))]
    pub node: Option<String>,
    /// The animation's name (default `inbetween`).
    #[serde(default, deserialize_with = "present")]
    #[schemars(length(max = 256))]
    pub animation: Option<String>,
    /// Bake every channel at the samples (`LINEAR`), even where an exact
    /// sampler exists: for importers that ignore `CUBICSPLINE` tangents
    /// (Blender 3.4's).
    #[serde(default)]
    pub bake: bool,
    /// Camera paths: the perspective camera's aspect ratio (width / height;
    /// absent: the viewport's).
    #[serde(default, deserialize_with = "present")]
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub aspect_ratio: Option<f64>,
    /// Camera paths: the near plane distance (default 0.1).
    #[serde(default, deserialize_with = "present")]
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub znear: Option<f64>,
    /// Camera paths: the far plane distance, > znear (absent: infinite).
    #[serde(default, deserialize_with = "present")]
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub zfar: Option<f64>,
}

/// The camera's near plane when the request gives none.
pub const DEFAULT_ZNEAR: f64 = 0.1;
/// The longest name echoed into a document.
const MAX_NAME: usize = 256;

impl GltfOptions {
    /// Refuses options out of their range, whatever representation the
    /// request asks for (the schema says so for every answer): the plans
    /// of `/v1/sample` and `/v1/camera-path` call it once, and keep what
    /// they checked for the glTF writer.
    pub fn check(&self) -> Result<(), Error> {
        for (name, pointer) in [
            (&self.node, "/gltf/node"),
            (&self.animation, "/gltf/animation"),
        ] {
            if name.as_ref().is_some_and(|n| n.chars().count() > MAX_NAME) {
                return Err(Error::unprocessable(
                    pointer,
                    format!("a glTF name here is at most {MAX_NAME} characters"),
                ));
            }
        }
        for (value, pointer) in [
            (self.znear, "/gltf/znear"),
            (self.zfar, "/gltf/zfar"),
            (self.aspect_ratio, "/gltf/aspect_ratio"),
        ] {
            if let Some(v) = value.filter(|&v| v <= 0.0) {
                return Err(Error::unprocessable(
                    pointer,
                    format!("must be greater than 0, got {v:?}"),
                ));
            }
        }
        let znear = self.znear.unwrap_or(DEFAULT_ZNEAR);
        if let Some(zfar) = self.zfar.filter(|&f| f <= znear) {
            return Err(Error::unprocessable(
                "/gltf/zfar",
                format!("zfar must be greater than znear ({znear:?}), got {zfar:?}"),
            ));
        }
        Ok(())
    }
}
