//! Measured error bounds, stated in the units the differential tests measure.

/// A kernel's measured error against the [`reference`](crate::reference) oracle.
///
/// The figures hold for every test case whose reference
/// [`margin`](crate::reference::Outcome::margin) is at least `band`: rays that pass no closer
/// than that (relative) distance to a hit/miss boundary (a silhouette, an edge, an interval end,
/// the parallel case). Inside the band, a kernel may report a hit where the reference misses or
/// the other way round; outside it, hit or miss always agrees and the errors below hold.
///
/// All three are relative, so they hold at any scene scale:
/// - `band` and `t` are distances divided by the scene's length scale `L` (for a sphere
///   `|O − C| + r`, for a plane the origin's distance from the coordinate origin plus the
///   plane's, for a triangle `|O − v0| + |v1 − v0| + |v2 − v0|`): `t` bounds
///   `|t − t_ref|·|D| / L`, the error of the hit's position along the ray;
/// - `normal` bounds `|n − n_ref|`, the angle between the normals in radians (to first order).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorBound {
    /// The boundary band: cases with a reference margin below it are not checked.
    pub band: f64,
    /// Largest `|t − t_ref|·|D| / L` outside the band.
    pub t: f64,
    /// Largest `|n − n_ref|` outside the band.
    pub normal: f64,
}
