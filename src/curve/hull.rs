//! Convex hulls of control points: the region a Bezier curve (and a
//! B-spline, and a NURBS curve with positive weights) never leaves, since
//! each of its points is a convex combination of them (course notes,
//! "Curvas de Bezier").
//!
//! 2-D: Andrew's monotone chain (sort, then a lower and an upper chain),
//! O(n log n). 3-D: Quickhull (Barber, Dobkin & Huhdanpaa 1996): a first
//! tetrahedron, every other point kept by a face it lies outside of, then
//! repeatedly the farthest such point joins the hull (the faces it sees
//! give way to a cone over their horizon, and their points are handed to
//! the cone's faces or dropped as inside). Orientation is decided by
//! Shewchuk's adaptive exact predicates (`robust`), so that nearly
//! coplanar input cannot make the hull inconsistent. Points on a face's
//! plane count as inside it: the hull's vertices are extreme points, and
//! coplanar faces may share a plane.
//!
//! Degenerate input has a hull of lower rank (its affine dimension): one
//! point (rank 0), a segment (rank 1: its two ends), and in 3-D a plane
//! polygon (rank 2: its vertices in order around it, and a fan of
//! triangles as its faces).

use std::collections::HashMap;

use robust::{Coord, Coord3D, orient2d, orient3d};

use super::roots::{Stop, Work};
use super::{MAX_DIM, Point};

/// A convex hull, as indices into the points it was made of.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Hull {
    /// The affine dimension of the points: 0 to 3.
    pub rank: usize,
    /// The vertices: 1-D the two ends; 2-D (and a plane 3-D hull) in
    /// counter-clockwise order from the lowest x (then y); 3-D in the
    /// order of the input.
    pub vertices: Vec<usize>,
    /// 3-D: triangles as positions in `vertices`, counter-clockwise seen
    /// from outside (the right-hand normal points out).
    pub faces: Vec<[usize; 3]>,
}

fn c2(p: &Point) -> Coord<f64> {
    Coord { x: p[0], y: p[1] }
}

fn c3(p: &Point) -> Coord3D<f64> {
    Coord3D {
        x: p[0],
        y: p[1],
        z: p[2],
    }
}

/// Index order by (x, y, z), -0 and 0 alike.
fn lexicographic(points: &[Point], dim: usize) -> impl Fn(&usize, &usize) -> std::cmp::Ordering {
    move |&a, &b| {
        (0..dim)
            .map(|d| (points[a][d] + 0.0).total_cmp(&(points[b][d] + 0.0)))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    }
}

/// The hull of numbers: the smallest and the largest.
pub fn hull_1d(points: &[Point]) -> Hull {
    let order = lexicographic(points, 1);
    let lo = (0..points.len()).min_by(&order).unwrap_or(0);
    let hi = (0..points.len()).max_by(&order).unwrap_or(0);
    if points.is_empty() || points[lo][0] == points[hi][0] {
        return Hull {
            rank: 0,
            vertices: vec![lo],
            faces: Vec::new(),
        };
    }
    Hull {
        rank: 1,
        vertices: vec![lo, hi],
        faces: Vec::new(),
    }
}

/// The hull of points in the plane (the first two coordinates): Andrew's
/// monotone chain, counter-clockwise from the lowest x (then y).
pub fn hull_2d(points: &[Point]) -> Hull {
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by(lexicographic(points, 2));
    order.dedup_by(|a, b| points[*a][..2] == points[*b][..2]);
    if order.len() <= 1 {
        return Hull {
            rank: 0,
            vertices: order,
            faces: Vec::new(),
        };
    }
    let turns_left = |o: usize, a: usize, b: usize| {
        orient2d(c2(&points[o]), c2(&points[a]), c2(&points[b])) > 0.0
    };
    let mut chain: Vec<usize> = Vec::with_capacity(2 * order.len());
    for pass in [
        &order[..],
        &order.iter().rev().copied().collect::<Vec<_>>()[..],
    ] {
        let start = chain.len();
        for &i in pass {
            while chain.len() >= start + 2
                && !turns_left(chain[chain.len() - 2], chain[chain.len() - 1], i)
            {
                chain.pop();
            }
            chain.push(i);
        }
        chain.pop();
    }
    let rank = if chain.len() <= 2 { 1 } else { 2 };
    Hull {
        rank,
        vertices: chain,
        faces: Vec::new(),
    }
}

/// Whether three points lie on one line, exactly: every projection onto a
/// coordinate plane is degenerate.
fn collinear(a: &Point, b: &Point, c: &Point) -> bool {
    [(0, 1), (1, 2), (2, 0)].iter().all(|&(i, j)| {
        let p = |q: &Point| Coord { x: q[i], y: q[j] };
        orient2d(p(a), p(b), p(c)) == 0.0
    })
}

fn sub(a: &Point, b: &Point) -> Point {
    let mut out = [0.0; MAX_DIM];
    for d in 0..3 {
        out[d] = a[d] - b[d];
    }
    out
}

fn dot(a: &Point, b: &Point) -> f64 {
    (0..3).map(|d| a[d] * b[d]).sum()
}

fn cross(a: &Point, b: &Point) -> Point {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
        0.0,
    ]
}

/// One triangle of the 3-D hull in the making: `adjacent[k]` lies across
/// the edge from `v[k]` to `v[(k + 1) % 3]`.
#[derive(Debug, Clone)]
struct Face {
    v: [usize; 3],
    adjacent: [usize; 3],
    alive: bool,
    /// Points outside this face that no earlier face claimed.
    outside: Vec<usize>,
}

/// Negative when `q` is strictly outside `face` (Shewchuk's orient3d is
/// positive below a plane whose points turn counter-clockwise from above).
fn side(points: &[Point], face: &[usize; 3], q: usize) -> f64 {
    orient3d(
        c3(&points[face[0]]),
        c3(&points[face[1]]),
        c3(&points[face[2]]),
        c3(&points[q]),
    )
}

/// The hull of points in space (the first three coordinates): Quickhull
/// from the largest tetrahedron's faces, each face taking its farthest
/// outside point in turn until no point is outside.
pub fn hull_3d(points: &[Point], work: &mut Work) -> Result<Hull, Stop> {
    let tetrahedron = match first_tetrahedron(points, work)? {
        Start::Tetrahedron(v) => v,
        Start::Lower(hull) => return Ok(hull),
    };
    let mut hull = Quickhull::around(tetrahedron);
    for q in (0..points.len()).filter(|q| !tetrahedron.contains(q)) {
        work.charge(4.0 * 30.0)?;
        if let Some(f) = (0..4).find(|&f| side(points, &hull.faces[f].v, q) < 0.0) {
            hull.faces[f].outside.push(q);
        }
    }
    let mut stack: Vec<usize> = (0..4).collect();
    while let Some(f) = stack.pop() {
        if !hull.faces[f].alive || hull.faces[f].outside.is_empty() {
            continue;
        }
        stack.extend(hull.expand(points, f, work)?);
    }
    Ok(hull.finish())
}

/// Where Quickhull starts: the largest tetrahedron, or the hull itself
/// when the points have a lower rank.
enum Start {
    Tetrahedron([usize; 4]),
    Lower(Hull),
}

/// The largest tetrahedron's vertices `[a, b, c, d]`, `abc` counter-clockwise
/// seen from outside (away from `d`); or, for points of a lower rank, their
/// hull (a point, a segment, a polygon).
fn first_tetrahedron(points: &[Point], work: &mut Work) -> Result<Start, Stop> {
    let n = points.len();
    let order = lexicographic(points, 3);
    let Some(a) = (0..n).min_by(&order) else {
        return Ok(Start::Lower(Hull {
            rank: 0,
            vertices: Vec::new(),
            faces: Vec::new(),
        }));
    };
    let far = |i: usize| dot(&sub(&points[i], &points[a]), &sub(&points[i], &points[a]));
    let b = (0..n)
        .max_by(|&i, &j| far(i).total_cmp(&far(j)))
        .unwrap_or(a);
    if points[b][..3] == points[a][..3] {
        return Ok(Start::Lower(Hull {
            rank: 0,
            vertices: vec![a],
            faces: Vec::new(),
        }));
    }
    work.charge(4.0 * n as f64)?;
    let ab = sub(&points[b], &points[a]);
    let area = |i: usize| {
        let c = cross(&ab, &sub(&points[i], &points[a]));
        dot(&c, &c)
    };
    let c = (0..n)
        .filter(|&i| !collinear(&points[a], &points[b], &points[i]))
        .max_by(|&i, &j| area(i).total_cmp(&area(j)));
    let Some(c) = c else {
        // A segment: its ends along the line.
        let along = |i: usize| dot(&sub(&points[i], &points[a]), &ab);
        let lo = (0..n)
            .min_by(|&i, &j| along(i).total_cmp(&along(j)))
            .unwrap_or(a);
        let hi = (0..n)
            .max_by(|&i, &j| along(i).total_cmp(&along(j)))
            .unwrap_or(b);
        return Ok(Start::Lower(Hull {
            rank: 1,
            vertices: vec![lo, hi],
            faces: Vec::new(),
        }));
    };
    let volume = |i: usize| side(points, &[a, b, c], i).abs();
    let d = (0..n)
        .max_by(|&i, &j| volume(i).total_cmp(&volume(j)))
        .unwrap_or(a);
    if volume(d) == 0.0 {
        return Ok(Start::Lower(planar(points, [a, b, c])));
    }
    Ok(Start::Tetrahedron(if side(points, &[a, b, c], d) > 0.0 {
        [a, b, c, d]
    } else {
        [a, c, b, d]
    }))
}

/// The 3-D hull in the making: its faces (dead ones kept, so that indices
/// stay), and per face the last round it was found visible and tested in.
struct Quickhull {
    faces: Vec<Face>,
    visible_at: Vec<usize>,
    tested_at: Vec<usize>,
    round: usize,
}

impl Quickhull {
    /// The tetrahedron's four faces, every face counter-clockwise from
    /// outside, each with its neighbours across its edges.
    fn around([a, b, c, d]: [usize; 4]) -> Self {
        let mut faces: Vec<Face> = [[a, b, c], [a, d, b], [b, d, c], [c, d, a]]
            .iter()
            .map(|&v| Face {
                v,
                adjacent: [0; 3],
                alive: true,
                outside: Vec::new(),
            })
            .collect();
        let mut edges = HashMap::new();
        for (f, face) in faces.iter().enumerate() {
            for k in 0..3 {
                edges.insert((face.v[k], face.v[(k + 1) % 3]), f);
            }
        }
        for face in faces.iter_mut() {
            for k in 0..3 {
                face.adjacent[k] = edges[&(face.v[(k + 1) % 3], face.v[k])];
            }
        }
        Quickhull {
            faces,
            visible_at: vec![usize::MAX; 4],
            tested_at: vec![usize::MAX; 4],
            round: 0,
        }
    }

    /// Takes face `f`'s farthest outside point into the hull: the faces it
    /// sees die, a cone of new faces joins it to their horizon, and their
    /// outside points go to the new faces. The new faces' indices.
    fn expand(
        &mut self,
        points: &[Point],
        f: usize,
        work: &mut Work,
    ) -> Result<std::ops::Range<usize>, Stop> {
        self.round += 1;
        let face_v = self.faces[f].v;
        let q = self.faces[f]
            .outside
            .iter()
            .copied()
            .min_by(|&i, &j| side(points, &face_v, i).total_cmp(&side(points, &face_v, j)))
            .unwrap_or(face_v[0]);
        let visible = self.visible_from(points, f, q, work)?;
        let new_faces = self.cone(&visible, q);
        let mut orphans = Vec::new();
        for &x in &visible {
            self.faces[x].alive = false;
            orphans.append(&mut self.faces[x].outside);
        }
        for r in orphans.into_iter().filter(|&r| r != q) {
            for new in new_faces.clone() {
                work.charge(30.0)?;
                if side(points, &self.faces[new].v, r) < 0.0 {
                    self.faces[new].outside.push(r);
                    break;
                }
            }
        }
        Ok(new_faces)
    }

    /// The faces `q` sees, found across edges from `f`, the one it was kept
    /// by.
    fn visible_from(
        &mut self,
        points: &[Point],
        f: usize,
        q: usize,
        work: &mut Work,
    ) -> Result<Vec<usize>, Stop> {
        let round = self.round;
        let mut visible = vec![f];
        self.visible_at[f] = round;
        self.tested_at[f] = round;
        let mut i = 0;
        while i < visible.len() {
            let x = visible[i];
            i += 1;
            for k in 0..3 {
                let y = self.faces[x].adjacent[k];
                if self.tested_at[y] == round {
                    continue;
                }
                self.tested_at[y] = round;
                work.charge(30.0)?;
                if side(points, &self.faces[y].v, q) < 0.0 {
                    self.visible_at[y] = round;
                    visible.push(y);
                }
            }
        }
        Ok(visible)
    }

    /// The cone over the horizon of `visible` to `q`: one new face per edge
    /// from a visible face to a hidden one, with the edge's direction kept,
    /// joined to its neighbours. The new faces' indices.
    fn cone(&mut self, visible: &[usize], q: usize) -> std::ops::Range<usize> {
        let faces = &mut self.faces;
        let mut starts = HashMap::new();
        let mut ends = HashMap::new();
        let first_new = faces.len();
        for &x in visible {
            for k in 0..3 {
                let y = faces[x].adjacent[k];
                if self.visible_at[y] == self.round {
                    continue;
                }
                let (u, w) = (faces[x].v[k], faces[x].v[(k + 1) % 3]);
                let new = faces.len();
                if let Some(back) =
                    (0..3).find(|&j| faces[y].v[j] == w && faces[y].v[(j + 1) % 3] == u)
                {
                    faces[y].adjacent[back] = new;
                }
                faces.push(Face {
                    v: [u, w, q],
                    adjacent: [y, usize::MAX, usize::MAX],
                    alive: true,
                    outside: Vec::new(),
                });
                self.visible_at.push(usize::MAX);
                self.tested_at.push(usize::MAX);
                starts.insert(u, new);
                ends.insert(w, new);
            }
        }
        for new in first_new..faces.len() {
            let [u, w, _] = faces[new].v;
            faces[new].adjacent[1] = starts.get(&w).copied().unwrap_or(new);
            faces[new].adjacent[2] = ends.get(&u).copied().unwrap_or(new);
        }
        first_new..faces.len()
    }

    /// The living faces, with the vertices they use (sorted) and their
    /// corners as indices into those.
    fn finish(self) -> Hull {
        let alive: Vec<[usize; 3]> = self.faces.iter().filter(|f| f.alive).map(|f| f.v).collect();
        let mut vertices: Vec<usize> = alive.iter().flatten().copied().collect();
        vertices.sort_unstable();
        vertices.dedup();
        let position: HashMap<usize, usize> =
            vertices.iter().enumerate().map(|(k, &v)| (v, k)).collect();
        let faces = alive
            .iter()
            .map(|f| f.map(|v| position.get(&v).copied().unwrap_or(0)))
            .collect();
        Hull {
            rank: 3,
            vertices,
            faces,
        }
    }
}

/// The hull of coplanar points in space (the plane through `a`, `b`, `c`):
/// the 2-D hull of their projection onto the coordinate plane the points'
/// plane is least tilted to (exact: dropping a coordinate), as a polygon and
/// its fan of triangles.
fn planar(points: &[Point], [a, b, c]: [usize; 3]) -> Hull {
    let normal = cross(&sub(&points[b], &points[a]), &sub(&points[c], &points[a]));
    // The coordinates kept, in cyclic order (y z, z x, x y), so that the
    // projection keeps orientation where the normal's dropped component is positive.
    let kept = |drop: usize| [(drop + 1) % 3, (drop + 2) % 3];
    let project = |drop: usize, p: &Point| {
        let [i, j] = kept(drop);
        [p[i], p[j], 0.0, 0.0]
    };
    let drop = (0..3)
        .filter(|&k| {
            let (pa, pb, pc) = (
                project(k, &points[a]),
                project(k, &points[b]),
                project(k, &points[c]),
            );
            orient2d(c2(&pa), c2(&pb), c2(&pc)) != 0.0
        })
        .max_by(|&i, &j| normal[i].abs().total_cmp(&normal[j].abs()))
        .unwrap_or(2);
    let projected: Vec<Point> = points.iter().map(|p| project(drop, p)).collect();
    let polygon = hull_2d(&projected);
    let faces = (1..polygon.vertices.len().saturating_sub(1))
        .map(|k| [0, k, k + 1])
        .collect();
    Hull {
        rank: 2,
        vertices: polygon.vertices,
        faces,
    }
}

/// A half-space `n . x <= c` with `|n| = 1`: the signed distance past it is `n . x - c`.
#[derive(Debug, Clone, Copy)]
struct Plane {
    normal: Point,
    offset: f64,
}

impl Plane {
    /// Through `a` with normal `n` (not normalised; `None` when it is 0).
    fn through(a: &Point, n: Point) -> Option<Self> {
        let len = dot(&n, &n).sqrt();
        if !(len > 0.0 && len.is_finite()) {
            return None;
        }
        let normal = n.map(|x| x / len);
        Some(Self {
            normal,
            offset: dot(&normal, a),
        })
    }

    fn past(&self, q: &Point) -> f64 {
        dot(&self.normal, q) - self.offset
    }
}

/// How far points lie outside a hull.
#[derive(Debug, Clone)]
pub struct Containment {
    /// The hull's supporting half-spaces (for a flat one, its edges' in
    /// the plane).
    walls: Vec<Plane>,
    /// A flat 3-D hull's plane (distance to it either way counts).
    plane: Option<Plane>,
    /// A hull of rank 0 or 1: the segment (or point) itself.
    segment: Option<(Point, Point)>,
    dim: usize,
}

impl Hull {
    /// What measures how far a point lies outside this hull of `points`
    /// (in `dim` dimensions).
    pub fn containment(&self, points: &[Point], dim: usize) -> Containment {
        let vertices: Vec<Point> = self
            .vertices
            .iter()
            .map(|&v| {
                let mut p = points[v];
                p[dim.min(MAX_DIM)..].fill(0.0);
                p
            })
            .collect();
        let m = vertices.len();
        let mut out = Containment {
            walls: Vec::new(),
            plane: None,
            segment: None,
            dim,
        };
        match (dim, self.rank) {
            (_, 0) if m > 0 => out.segment = Some((vertices[0], vertices[0])),
            (_, 1) => out.segment = Some((vertices[0], vertices[m - 1])),
            (2, 2) => {
                // Counter-clockwise: the outward normal of edge a -> b is (dy, -dx).
                for k in 0..m {
                    let (a, b) = (vertices[k], vertices[(k + 1) % m]);
                    out.walls
                        .extend(Plane::through(&a, [b[1] - a[1], a[0] - b[0], 0.0, 0.0]));
                }
            }
            (3, 2) => out.flat_polygon(&vertices),
            (3, 3) => {
                for f in &self.faces {
                    out.walls
                        .extend(face_wall([vertices[f[0]], vertices[f[1]], vertices[f[2]]]));
                }
            }
            _ => {}
        }
        out
    }
}

/// The supporting plane of a face of a 3-D hull, from the corner opposite
/// the longest edge (its angle is the widest, so the cross product is the
/// most accurate). A sliver (three points in line to rounding: a smooth key
/// between its handles) is no facet of the hull: its normal is rounding
/// noise that would put curve samples outside it, while its neighbours
/// bound the hull there. Kept when its angle's sine is over 1e-6, the
/// normal is good to 1e-10, the containment tolerance.
fn face_wall([p, q, r]: [Point; 3]) -> Option<Plane> {
    let len2 = |u: &Point, v: &Point| {
        let d = sub(u, v);
        dot(&d, &d)
    };
    let (a, b, c) = match [len2(&q, &r), len2(&r, &p), len2(&p, &q)] {
        [x, y, z] if x >= y && x >= z => (p, q, r),
        [_, y, z] if y >= z => (q, r, p),
        _ => (r, p, q),
    };
    let (u, v) = (sub(&b, &a), sub(&c, &a));
    let n = cross(&u, &v);
    if dot(&n, &n).sqrt() > 1e-6 * (dot(&u, &u) * dot(&v, &v)).sqrt() {
        Plane::through(&a, n)
    } else {
        None
    }
}

impl Containment {
    /// A flat 3-D hull, the polygon `vertices`: its plane, from the widest
    /// triangle of vertices (the vertex farthest from the first, then the
    /// one farthest from their line), and its edges' walls in the plane.
    /// Points in line to rounding (a straight composite_bezier piece: two
    /// keys and their handles) are flat for the exact predicates, but no
    /// plane through them is known: a segment then.
    fn flat_polygon(&mut self, vertices: &[Point]) {
        let m = vertices.len();
        let (a, far) = (vertices[0], |p: &Point, q: &Point| {
            dot(&sub(p, q), &sub(p, q))
        });
        let b = vertices[1..].iter().fold(a, |best, &p| {
            if far(&p, &a) > far(&best, &a) {
                p
            } else {
                best
            }
        });
        let ab = sub(&b, &a);
        let (c, normal) = vertices[1..].iter().fold((a, [0.0; MAX_DIM]), |best, &p| {
            let n = cross(&ab, &sub(&p, &a));
            if dot(&n, &n) > dot(&best.1, &best.1) {
                (p, n)
            } else {
                best
            }
        });
        if dot(&normal, &normal).sqrt() <= 1e-6 * (far(&b, &a) * far(&c, &a)).sqrt() {
            let a = vertices.iter().fold(b, |best, &p| {
                if far(&p, &b) > far(&best, &b) {
                    p
                } else {
                    best
                }
            });
            self.segment = Some((a, b));
            return;
        }
        self.plane = Plane::through(&a, normal);
        // Either way round, an edge's outward normal in the plane is
        // (b - a) x N or its opposite: the one the centroid is behind.
        let centroid = vertices.iter().fold([0.0; MAX_DIM], |s, p| {
            [
                s[0] + p[0] / m as f64,
                s[1] + p[1] / m as f64,
                s[2] + p[2] / m as f64,
                0.0,
            ]
        });
        for k in 0..m {
            let (a, b) = (vertices[k], vertices[(k + 1) % m]);
            if let Some(wall) = Plane::through(&a, cross(&sub(&b, &a), &normal)) {
                self.walls.push(if wall.past(&centroid) > 0.0 {
                    Plane::through(&a, wall.normal.map(|x| -x)).unwrap_or(wall)
                } else {
                    wall
                });
            }
        }
    }
}

impl Containment {
    /// How far `q` lies outside (0 inside; past a supporting plane, the
    /// largest such distance, which is the distance near a face).
    pub fn excess(&self, q: &Point) -> f64 {
        let mut q = *q;
        q[self.dim.min(MAX_DIM)..].fill(0.0);
        if let Some((a, b)) = self.segment {
            let ab = sub4(&b, &a);
            let len2 = dot4(&ab, &ab);
            let s = if len2 > 0.0 {
                (dot4(&sub4(&q, &a), &ab) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let foot: Point = std::array::from_fn(|d| a[d] + s * ab[d]);
            let gap = sub4(&q, &foot);
            return dot4(&gap, &gap).sqrt();
        }
        let walls = self.walls.iter().map(|w| w.past(&q)).fold(0.0, f64::max);
        let plane = self.plane.map_or(0.0, |p| p.past(&q).abs());
        walls.max(plane)
    }
}

fn sub4(a: &Point, b: &Point) -> Point {
    std::array::from_fn(|d| a[d] - b[d])
}

fn dot4(a: &Point, b: &Point) -> f64 {
    (0..MAX_DIM).map(|d| a[d] * b[d]).sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::{Duration, Instant};

    fn work() -> Work {
        Work::new(1e12, Instant::now() + Duration::from_secs(60))
    }

    fn p(x: f64, y: f64, z: f64) -> Point {
        [x, y, z, 0.0]
    }

    #[test]
    fn a_square_with_inner_and_edge_points() {
        let pts = [
            p(1.0, 1.0, 0.0),
            p(0.0, 0.0, 0.0),
            p(0.5, 0.0, 0.0),
            p(1.0, 0.0, 0.0),
            p(0.0, 1.0, 0.0),
            p(0.5, 0.5, 0.0),
            p(0.0, 0.0, 0.0),
        ];
        let h = hull_2d(&pts);
        assert_eq!(h.vertices, vec![1, 3, 0, 4]);
        assert_eq!(h.rank, 2);
        let line = hull_2d(&[p(0.0, 0.0, 0.0), p(2.0, 2.0, 0.0), p(1.0, 1.0, 0.0)]);
        assert_eq!((line.rank, line.vertices), (1, vec![0, 1]));
        let c = h.containment(&pts, 2);
        assert_eq!(c.excess(&p(0.5, 0.5, 0.0)), 0.0);
        assert!((c.excess(&p(1.5, 0.5, 0.0)) - 0.5).abs() < 1e-15);
    }

    #[test]
    fn a_cube_with_points_inside_and_on_its_faces() {
        let mut pts = Vec::new();
        for i in 0..8 {
            pts.push(p(
                (i & 1) as f64,
                ((i >> 1) & 1) as f64,
                ((i >> 2) & 1) as f64,
            ));
        }
        pts.push(p(0.5, 0.5, 0.5));
        pts.push(p(0.5, 0.5, 1.0));
        pts.push(p(1.0, 0.5, 0.5));
        let h = hull_3d(&pts, &mut work()).unwrap();
        assert_eq!(h.rank, 3);
        assert_eq!(h.vertices, (0..8).collect::<Vec<_>>());
        assert_eq!(h.faces.len(), 12);
        // Every face's right-hand normal points away from the centre.
        for f in &h.faces {
            let [a, b, c] = f.map(|k| pts[h.vertices[k]]);
            let n = cross(&sub(&b, &a), &sub(&c, &a));
            assert!(dot(&n, &sub(&a, &p(0.5, 0.5, 0.5))) > 0.0, "{f:?}");
        }
        let c = h.containment(&pts, 3);
        assert_eq!(c.excess(&p(0.2, 0.9, 0.1)), 0.0);
        assert!((c.excess(&p(0.5, 0.5, 1.25)) - 0.25).abs() < 1e-15);
    }

    #[test]
    fn degenerate_space_hulls() {
        let square = [
            p(0.0, 0.0, 1.0),
            p(1.0, 0.0, 1.0),
            p(1.0, 1.0, 1.0),
            p(0.0, 1.0, 1.0),
            p(0.5, 0.5, 1.0),
        ];
        let h = hull_3d(&square, &mut work()).unwrap();
        assert_eq!((h.rank, h.vertices.len(), h.faces.len()), (2, 4, 2));
        let c = h.containment(&square, 3);
        assert_eq!(c.excess(&p(0.5, 0.25, 1.0)), 0.0);
        assert!((c.excess(&p(0.5, 0.5, 1.5)) - 0.5).abs() < 1e-15);
        assert!((c.excess(&p(1.5, 0.5, 1.0)) - 0.5).abs() < 1e-15);
        let line = [p(0.0, 0.0, 0.0), p(3.0, 3.0, 3.0), p(1.0, 1.0, 1.0)];
        let h = hull_3d(&line, &mut work()).unwrap();
        assert_eq!((h.rank, h.vertices), (1, vec![0, 1]));
        let one = [p(1.0, 2.0, 3.0), p(1.0, 2.0, 3.0)];
        assert_eq!(hull_3d(&one, &mut work()).unwrap().rank, 0);
    }

    #[test]
    fn many_points_on_a_helix_are_all_vertices() {
        let pts: Vec<Point> = (0..5000)
            .map(|i| {
                let a = i as f64 * 0.001;
                p(a.cos(), a.sin(), a * 0.1)
            })
            .collect();
        let h = hull_3d(&pts, &mut work()).unwrap();
        assert_eq!(h.vertices.len(), 5000);
        // Euler: a triangulated sphere with V vertices has 2V - 4 faces.
        assert_eq!(h.faces.len(), 2 * 5000 - 4);
        let c = h.containment(&pts, 3);
        assert!(pts.iter().all(|q| c.excess(q) < 1e-12));
    }
}
