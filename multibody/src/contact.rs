//! Where a toroidal tire touches the road.
//!
//! The tire is a torus: its crown centre line is the circle of radius R − ρ
//! around the wheel centre in the wheel plane, its cross-section a circle of
//! radius ρ (R: wheel radius to the crown, ρ: crown radius). On the road's
//! local tangent plane (normal n, up) the lowest crown-circle point is
//! Q = C + (R − ρ) d, d the unit vector of the wheel plane most opposed to n,
//! and the undeformed tire's lowest point is P = Q − ρ n. The penetration is
//! δ = (p₀ − P)·n (p₀ on the road); the road point P + δ n is the contact
//! centre. The tangent plane is re-probed below P [`CONTACT_ITERATIONS`] times
//! (exact on a plane after the first).
//!
//! Forces act at P, the tire point at the unloaded radius, and the slips use
//! the tread velocity there: the effective rolling radius is the unloaded R,
//! as in the paper's slip definitions (a rigid-ring refinement, ≈ R − δ/3, is
//! not modelled).

use rapier3d_f64::math::Vector;

use crate::road::Ground;

/// Tangent-plane re-probes of the contact search [-].
pub const CONTACT_ITERATIONS: usize = 2;

/// The contact of one tire, engine axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// Undeformed tire's lowest point P, δ below the road: where the tire
    /// forces act by default (`ForcePoint::UndeformedBottom`) [m].
    pub point: Vector,
    /// Contact centre on the road, P + δ n (Pacejka's contact point C; the
    /// force point of `ForcePoint::Road`) [m].
    pub road_point: Vector,
    /// Road normal, up [-].
    pub normal: Vector,
    /// Penetration δ, positive in contact [m].
    pub penetration: f64,
    /// Tire frame x: the wheel heading in the road plane [-].
    pub heading: Vector,
    /// Tire frame y: to the right in the road plane [-].
    pub lateral: Vector,
    /// Camber φ* of the wheel plane from the road normal, positive leaning right [rad].
    pub camber: f64,
}

/// Locate the contact of a tire with centre `centre` and unit spin axis
/// `right` (pointing to the wheel's right), wheel radius `radius` R and
/// crown radius `crown` ρ [m].
pub fn locate(ground: &Ground, centre: Vector, right: Vector, radius: f64, crown: f64) -> Contact {
    let mut plane = ground.probe(centre);
    let mut c = geometry(centre, right, radius, crown, plane.normal, plane.point);
    for _ in 0..CONTACT_ITERATIONS {
        plane = ground.probe(c.point);
        c = geometry(centre, right, radius, crown, plane.normal, plane.point);
    }
    c
}

fn geometry(
    centre: Vector,
    right: Vector,
    radius: f64,
    crown: f64,
    n: Vector,
    p0: Vector,
) -> Contact {
    let in_plane = n - right * n.dot(right);
    let down = -in_plane.normalize();
    let q = centre + down * (radius - crown);
    let point = q - n * crown;
    let penetration = (p0 - point).dot(n);
    let heading = n.cross(right).normalize();
    let lateral = (-n).cross(heading);
    let camber = (-right.dot(n)).clamp(-1.0, 1.0).asin();
    Contact {
        point,
        road_point: point + n * penetration,
        normal: n,
        penetration,
        heading,
        lateral,
        camber,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::axes::to_engine;
    use crate::road::Road;

    #[test]
    fn upright_and_leaning_torus_on_flat_road() {
        let g = Ground::new(&Road::default());
        let (r, rho) = (0.3, 0.08);
        // Upright, centre 0.295 m high: 5 mm penetration, heading +x.
        let c = locate(
            &g,
            Vector::new(0.0, 0.0, 0.295),
            to_engine([0.0, 1.0, 0.0]),
            r,
            rho,
        );
        assert!((c.penetration - 0.005).abs() < 1e-12);
        assert!((c.heading - Vector::X).length() < 1e-12);
        assert!((c.lateral - to_engine([0.0, 1.0, 0.0])).length() < 1e-12);
        assert!(c.camber.abs() < 1e-12);
        // Leaning right by phi about the heading: the paper's right axis tilts down.
        let phi: f64 = 0.4;
        let right = to_engine([0.0, phi.cos(), phi.sin()]);
        let h = (r - rho) * phi.cos() + rho;
        let c = locate(&g, Vector::new(0.0, 0.0, h - 0.002), right, r, rho);
        assert!((c.camber - phi).abs() < 1e-12, "{}", c.camber);
        assert!((c.penetration - 0.002).abs() < 1e-12);
        // The contact lies (R - rho) sin(phi) to the left of the centre: rho sin(phi)
        // towards the lean side of a thin disc's (R sin(phi)).
        let side = crate::axes::to_paper(c.road_point)[1];
        assert!((side + (r - rho) * phi.sin()).abs() < 1e-12, "{side}");
    }
}
