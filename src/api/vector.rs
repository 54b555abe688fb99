//! A keyframe value on the wire: a number (dimension 1) or an array of 1 to 4
//! numbers, parsed without allocating.

use std::fmt;

use schemars::{JsonSchema, Schema, SchemaGenerator, json_schema};
use serde::de::{self, Deserialize, Deserializer, SeqAccess, Visitor};

use crate::curve::{MAX_DIM, Point};

/// A value of dimension 1 to 4; `scalar` records that it was a bare number
/// (which broadcasts where a per-dimension quantity is expected).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vector {
    pub len: usize,
    pub data: Point,
    pub scalar: bool,
}

impl Default for Vector {
    /// The number 0.
    fn default() -> Self {
        VectorVisitor::scalar(0.0)
    }
}

impl Vector {
    /// The coordinates as a slice.
    pub fn as_slice(&self) -> &[f64] {
        &self.data[..self.len]
    }

    /// The value widened to `dim` coordinates: a bare number fills every
    /// coordinate; otherwise the dimension must match.
    pub fn broadcast(&self, dim: usize) -> Option<Point> {
        if self.scalar {
            Some([self.data[0]; MAX_DIM])
        } else if self.len == dim {
            Some(self.data)
        } else {
            None
        }
    }
}

impl<'de> Deserialize<'de> for Vector {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_any(VectorVisitor)
    }
}

impl JsonSchema for Vector {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Vector".into()
    }

    fn json_schema(_: &mut SchemaGenerator) -> Schema {
        json_schema!({
            "description": "A number (dimension 1, or the same number for every dimension) or an array of 1 to 4 numbers.",
            "oneOf": [
                {"type": "number"},
                {"type": "array", "prefixItems": [{"type": "number"}], "items": false, "minItems": 1, "maxItems": 1},
                {"type": "array", "prefixItems": [{"type": "number"}, {"type": "number"}], "items": false, "minItems": 2, "maxItems": 2},
                {"type": "array", "prefixItems": [{"type": "number"}, {"type": "number"}, {"type": "number"}], "items": false, "minItems": 3, "maxItems": 3},
                {"type": "array", "prefixItems": [{"type": "number"}, {"type": "number"}, {"type": "number"}, {"type": "number"}], "items": false, "minItems": 4, "maxItems": 4}
            ]
        })
    }
}

impl serde::Serialize for Vector {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        if self.scalar {
            serializer.serialize_f64(self.data[0])
        } else {
            self.as_slice().serialize(serializer)
        }
    }
}

struct VectorVisitor;

impl VectorVisitor {
    fn scalar(x: f64) -> Vector {
        Vector {
            len: 1,
            data: [x, 0.0, 0.0, 0.0],
            scalar: true,
        }
    }
}

impl<'de> Visitor<'de> for VectorVisitor {
    type Value = Vector;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a number or an array of 1 to 4 numbers")
    }

    fn visit_f64<E: de::Error>(self, x: f64) -> Result<Vector, E> {
        Ok(Self::scalar(x))
    }

    fn visit_i64<E: de::Error>(self, x: i64) -> Result<Vector, E> {
        Ok(Self::scalar(x as f64))
    }

    fn visit_u64<E: de::Error>(self, x: u64) -> Result<Vector, E> {
        Ok(Self::scalar(x as f64))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Vector, A::Error> {
        let mut data = [0.0; MAX_DIM];
        let mut len = 0;
        while let Some(x) = seq.next_element::<f64>()? {
            if len == MAX_DIM {
                return Err(de::Error::invalid_length(
                    len + 1,
                    &"an array of 1 to 4 numbers",
                ));
            }
            data[len] = x;
            len += 1;
        }
        if len == 0 {
            return Err(de::Error::invalid_length(0, &"an array of 1 to 4 numbers"));
        }
        Ok(Vector {
            len,
            data,
            scalar: false,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_and_arrays() {
        let v: Vector = serde_json::from_str("2").unwrap();
        assert_eq!((v.len, v.scalar, v.as_slice()), (1, true, &[2.0][..]));
        let v: Vector = serde_json::from_str("[1, 2.5, -3]").unwrap();
        assert_eq!(
            (v.len, v.scalar, v.as_slice()),
            (3, false, &[1.0, 2.5, -3.0][..])
        );
        assert!(serde_json::from_str::<Vector>("[]").is_err());
        assert!(serde_json::from_str::<Vector>("[1,2,3,4,5]").is_err());
        assert!(serde_json::from_str::<Vector>("\"x\"").is_err());
        assert!(serde_json::from_str::<Vector>("1e400").is_err());
    }
}
