//! How a frame's bodies become instanced draws: one draw per mesh and pass, the bodies' axes and up arrows
//! as extra instances. Plain data, testable without a GPU.

use crate::body::{Body, Kind};

/// What an instance is drawn with: a body's own mesh, its axes, or its up arrow (the arrow mesh again).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mesh {
    /// The mesh of a [`Kind`].
    Kind(Kind),
    /// The body axes (three arrows in the axis colours).
    Axes,
}

/// One instanced draw: a mesh and a run of instances in the instance buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Draw {
    /// What to draw.
    pub mesh: Mesh,
    /// First instance.
    pub first: u32,
    /// How many.
    pub count: u32,
}

/// The instances of one frame and its draws, grouped by pass and mesh: one instanced draw per mesh and
/// pass. Kept between frames so that steady-state frames allocate nothing.
#[derive(Clone, Debug, Default)]
pub struct DrawList {
    /// Instance records in draw order: bodies, and their axes and up arrows as extra instances (scaled by
    /// the length, in the mesh's own colours).
    pub instances: Vec<Body>,
    /// Draws of the opaque pass.
    pub opaque: Vec<Draw>,
    /// Draws of the translucent pass (after the opaque one, without writing depth).
    pub translucent: Vec<Draw>,
}

impl DrawList {
    /// Regroups `bodies` into instances and draws, replacing what was there.
    pub fn rebuild(&mut self, bodies: &[Body]) {
        self.instances.clear();
        self.opaque.clear();
        self.translucent.clear();
        for translucent in [false, true] {
            for set in InstanceSet::IN_DRAW_ORDER {
                let first = self.instances.len() as u32;
                for b in bodies.iter().filter(|b| b.is_translucent() == translucent) {
                    if let Some(instance) = set.instance_of(b) {
                        self.instances.push(instance);
                    }
                }
                let count = self.instances.len() as u32 - first;
                if count > 0 {
                    let draw = Draw { mesh: set.mesh(), first, count };
                    if translucent { self.translucent.push(draw) } else { self.opaque.push(draw) }
                }
            }
        }
    }
}

/// The instances one draw takes from the bodies: those of one kind, or every body's axes or up arrow.
#[derive(Clone, Copy, Debug)]
enum InstanceSet {
    Bodies(Kind),
    Axes,
    UpArrows,
}

impl InstanceSet {
    /// Every kind's bodies, then the axes, then the up arrows.
    const IN_DRAW_ORDER: [InstanceSet; Kind::ALL.len() + 2] = [
        InstanceSet::Bodies(Kind::Airplane),
        InstanceSet::Bodies(Kind::Camera),
        InstanceSet::Bodies(Kind::Ring),
        InstanceSet::Bodies(Kind::Sphere),
        InstanceSet::Bodies(Kind::Arrow),
        InstanceSet::Bodies(Kind::Bone),
        InstanceSet::Bodies(Kind::Brick),
        InstanceSet::Axes,
        InstanceSet::UpArrows,
    ];

    fn mesh(self) -> Mesh {
        match self {
            Self::Bodies(k) => Mesh::Kind(k),
            Self::Axes => Mesh::Axes,
            // An up arrow is the arrow mesh again.
            Self::UpArrows => Mesh::Kind(Kind::Arrow),
        }
    }

    /// `b`'s instance in this set, if it has one: the body itself, or its axes or up arrow at the body's
    /// place and turn, scaled by their length, in the mesh's own colours.
    fn instance_of(self, b: &Body) -> Option<Body> {
        let extra = |len: f32| (len > 0.0).then_some(Body { scale: b.scale * len, tint_amount: 0.0, ..*b });
        match self {
            Self::Bodies(k) => (b.kind == k as u32 as f32).then_some(*b),
            Self::Axes => extra(b.axes),
            Self::UpArrows => extra(b.up),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two airplanes and a ghost with axes: one opaque airplane draw of 2, one translucent of 1, the
    /// ghost's axes translucent too, scaled by their length and untinted.
    #[test]
    fn draws_group_by_pass_and_mesh() {
        let plane = Body::new(Kind::Airplane);
        let mut ghost = Body::new(Kind::Airplane);
        ghost.opacity = 0.3;
        ghost.axes = 1.5;
        ghost.scale = 2.0;
        ghost.tint_amount = 1.0;
        let mut list = DrawList::default();
        list.rebuild(&[plane, ghost, plane]);
        assert_eq!(list.opaque, [Draw { mesh: Mesh::Kind(Kind::Airplane), first: 0, count: 2 }]);
        assert_eq!(
            list.translucent,
            [
                Draw { mesh: Mesh::Kind(Kind::Airplane), first: 2, count: 1 },
                Draw { mesh: Mesh::Axes, first: 3, count: 1 }
            ]
        );
        assert_eq!(list.instances[3].scale, 3.0);
        assert_eq!(list.instances[3].tint_amount, 0.0);
        // Rebuilding replaces, it does not append.
        list.rebuild(&[plane]);
        assert_eq!(list.instances.len(), 1);
    }

    /// An up arrow is an extra instance of the arrow mesh, drawn after the bodies' own arrows.
    #[test]
    fn up_arrows_use_the_arrow_mesh() {
        let mut cam = Body::new(Kind::Camera);
        cam.up = 2.0;
        let mut list = DrawList::default();
        list.rebuild(&[cam, Body::new(Kind::Arrow)]);
        let meshes: Vec<Mesh> = list.opaque.iter().map(|d| d.mesh).collect();
        assert_eq!(meshes, [Mesh::Kind(Kind::Camera), Mesh::Kind(Kind::Arrow), Mesh::Kind(Kind::Arrow)]);
        assert_eq!(list.instances[2].scale, 2.0);
    }
}
