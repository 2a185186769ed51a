//! The machine's parts for a 3D view ([`interface::Scene`]): every body at
//! its mass centre with rapier's orientation, each tire's contact centre on
//! the road with the force the machine applies there ([`WheelEval::force`]),
//! all turned into paper axes at the one boundary ([`crate::axes`]).

use rapier3d_f64::dynamics::RigidBodyHandle;
use vehicle::WheelId;

use interface::scene::inertia_box;
use interface::{Body, BodyShape, ContactForce, Pose, Scene, Shape};

use rapier3d_f64::math::Vector;

use crate::axes::{V3, to_engine, to_paper};
use crate::bodies::Part;
use crate::machine::Machine;
use crate::wheel::WheelEval;

/// Smallest edge of a part's drawn box [m]: for inertias no uniform box has.
pub const MIN_BOX_EDGE_M: f64 = 0.02;

impl Machine {
    /// The bodies with the handle of the rapier body that carries each and
    /// the part's mass centre in that body's axes, in [`Body::ALL`] order
    /// (the rider only when a body of its own; the swingarm and sliders
    /// welded into their frames (`Config::weld_locked_parts`) are shown
    /// where the weld holds them; the flywheel, inside the main frame, not
    /// shown).
    fn shown_bodies(&self) -> Vec<(Body, RigidBodyHandle, Vector)> {
        let r = &self.desc.rig;
        let s = &self.desc.split;
        // A welded part sits at its static offset from its carrier's centre
        // (bodies are built unrotated: the static axes are the body's).
        let welded = |own: Option<RigidBodyHandle>, carrier: RigidBodyHandle, part: V3, at: V3| {
            own.map_or((carrier, to_engine(part) - to_engine(at)), |h| {
                (h, Vector::ZERO)
            })
        };
        let (sw, sw_at) = welded(
            r.swingarm,
            r.main_frame,
            s.swingarm.centre,
            s.main_frame.centre,
        );
        let (sl, sl_at) = welded(
            r.sliders,
            r.steering_head,
            s.sliders.centre,
            s.steering_head.centre,
        );
        [
            (Body::RearFrame, Some((r.main_frame, Vector::ZERO))),
            (Body::Rider, r.rider.map(|h| (h, Vector::ZERO))),
            (Body::Swingarm, Some((sw, sw_at))),
            (Body::RearWheel, Some((r.rear_wheel, Vector::ZERO))),
            (Body::FrontFrame, Some((r.steering_head, Vector::ZERO))),
            (Body::ForkSliders, Some((sl, sl_at))),
            (Body::FrontWheel, Some((r.front_wheel, Vector::ZERO))),
        ]
        .into_iter()
        .filter_map(|(b, h)| h.map(|(h, at)| (b, h, at)))
        .collect()
    }

    /// Where the parts are now (paper axes).
    pub fn scene(&self) -> Scene {
        let bodies = self
            .shown_bodies()
            .into_iter()
            .map(|(b, h, offset)| {
                // The pose only: `Machine::body` would also work out the
                // body's velocity from the multibody's Jacobian.
                let at = self.state.sets.bodies[h].position();
                let q = at.rotation;
                // The half turn about x between the axes conjugates a
                // rotation's quaternion into (w, x, −y, −z).
                let pose = Pose {
                    position: to_paper(at.translation + q * offset),
                    orientation: [q.w, q.x, -q.y, -q.z],
                };
                (b, pose)
            })
            .collect();
        let contact = |e: &WheelEval| ContactForce {
            point: to_paper(e.contact.road_point),
            force: to_paper(e.force()),
        };
        let [rear, front] = WheelId::BOTH.map(|w| contact(&self.wheel(w)));
        Scene {
            bodies,
            rear,
            front,
        }
    }

    /// What the bodies look like: each part the uniform box of its mass and
    /// inertia's diagonal ([`inertia_box`]), each wheel its tire's contact
    /// shape (torus, or disc when the crown is thin).
    pub fn shapes(&self) -> Vec<BodyShape> {
        let d = &*self.desc;
        let s = &d.split;
        let part = |p: &Part| Shape::Box {
            size: inertia_box(
                p.mass,
                [p.inertia[0][0], p.inertia[1][1], p.inertia[2][2]],
                MIN_BOX_EDGE_M,
            ),
        };
        let wheel = |w: WheelId| {
            let t = &d.tires[w as usize];
            Shape::Wheel {
                radius: t.radius,
                crown_radius: t.crown,
            }
        };
        self.shown_bodies()
            .into_iter()
            .map(|(body, ..)| BodyShape {
                body,
                shape: match body {
                    Body::RearFrame => part(&s.main_frame),
                    Body::Rider => part(s.rider.as_ref().unwrap_or(&s.main_frame)),
                    Body::Swingarm => part(&s.swingarm),
                    Body::RearWheel => wheel(WheelId::Rear),
                    Body::FrontFrame => part(&s.steering_head),
                    Body::ForkSliders => part(&s.sliders),
                    Body::FrontWheel => wheel(WheelId::Front),
                },
            })
            .collect()
    }
}
