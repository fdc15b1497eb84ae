//! BioVision BVH motion capture (slide 1): read, write and sample.
//!
//! A BVH file is a `HIERARCHY` of joints — `ROOT`, `JOINT`, `End Site`, each with an `OFFSET` from its
//! parent and (but for end sites) a list of `CHANNELS` — and a `MOTION` section: `Frames:`, `Frame Time:`
//! and one row of numbers per frame, the channels' values in the order the hierarchy lists them.
//!
//! Conventions, as the common readers have them (three.js's `BVHLoader`, Blender's importer):
//! - a joint's rotation channels (degrees) compose in the order they are listed, `R = R_ch1 · R_ch2 ·
//!   R_ch3` (the first is the outermost: intrinsic axes), through [`crate::euler::EulerOrder`] when there
//!   are three;
//! - its position channels are a translation added to its `OFFSET`, in the parent's frame;
//! - an `End Site` is a joint with no channels: the tip of its parent's bone.
//!
//! Written here, not taken from a crate: `bvh_anim` (the one BVH crate) has had no release since 2020,
//! reports errors without columns, and has no limits on what a file may ask for; the reader is 300 lines
//! with no dependency, which keeps the wasm small.

mod parse;
mod sample;
mod write;

pub use parse::{BvhError, BvhErrorKind, BvhLimits};
pub use sample::{FrameInterp, LocalPose};

use glam::DVec3;

/// One of the six channels a joint can have.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Channel {
    /// Translation along x.
    Xposition,
    /// Translation along y.
    Yposition,
    /// Translation along z.
    Zposition,
    /// Rotation about x, degrees.
    Xrotation,
    /// Rotation about y, degrees.
    Yrotation,
    /// Rotation about z, degrees.
    Zrotation,
}

impl Channel {
    /// All six, in the order of their axes, positions first.
    pub const ALL: [Channel; 6] =
        [Self::Xposition, Self::Yposition, Self::Zposition, Self::Xrotation, Self::Yrotation, Self::Zrotation];

    /// The name as a file writes it (`"Xposition"`, …, `"Zrotation"`).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Xposition => "Xposition",
            Self::Yposition => "Yposition",
            Self::Zposition => "Zposition",
            Self::Xrotation => "Xrotation",
            Self::Yrotation => "Yrotation",
            Self::Zrotation => "Zrotation",
        }
    }

    /// The channel named `name`, matched as the common readers do: exactly, or ignoring ASCII case.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.name().eq_ignore_ascii_case(name))
    }

    /// The axis, 0 = x, 1 = y, 2 = z.
    #[must_use]
    pub fn axis(self) -> u8 {
        match self {
            Self::Xposition | Self::Xrotation => 0,
            Self::Yposition | Self::Yrotation => 1,
            Self::Zposition | Self::Zrotation => 2,
        }
    }

    /// Whether this is a rotation channel.
    #[must_use]
    pub fn is_rotation(self) -> bool {
        matches!(self, Self::Xrotation | Self::Yrotation | Self::Zrotation)
    }
}

/// One joint of the hierarchy (end sites included, as joints with no channels).
#[derive(Clone, Debug, PartialEq)]
pub struct BvhJoint {
    /// The name (`"End Site"` for an end site).
    pub name: String,
    /// The parent's index, `None` for a root.
    pub parent: Option<usize>,
    /// The offset from the parent, in the parent's frame (the file's units).
    pub offset: DVec3,
    /// The channels, in the file's order.
    pub channels: Vec<Channel>,
    /// Whether this is an `End Site`.
    pub end_site: bool,
    /// Index of this joint's first value in a frame's row.
    pub first_value: usize,
}

/// A parsed BVH file: the hierarchy in file order (parents before children) and the motion's values.
///
/// Two clips are equal when their hierarchy, frame time and values are (the cache below is not compared).
#[derive(Clone, Debug)]
pub struct Bvh {
    joints: Vec<BvhJoint>,
    frame_time: f64,
    frames: usize,
    /// Row after row, `channel_count` values each.
    values: Vec<f64>,
    channel_count: usize,
    /// Every frame's local rotation of every joint (frame after frame), composed from the channels once,
    /// on the first sampling by slerp or step: the playback's hot loop then only slerps.
    rotations: std::sync::OnceLock<Vec<glam::DQuat>>,
}

impl PartialEq for Bvh {
    fn eq(&self, other: &Self) -> bool {
        self.joints == other.joints
            && self.frame_time == other.frame_time
            && self.frames == other.frames
            && self.values == other.values
    }
}

impl Bvh {
    /// The joints, in file order.
    #[must_use]
    pub fn joints(&self) -> &[BvhJoint] {
        &self.joints
    }

    /// How many joints (end sites included).
    #[must_use]
    pub fn joint_count(&self) -> usize {
        self.joints.len()
    }

    /// How many frames of motion.
    #[must_use]
    pub fn frame_count(&self) -> usize {
        self.frames
    }

    /// Seconds per frame.
    #[must_use]
    pub fn frame_time(&self) -> f64 {
        self.frame_time
    }

    /// The clip's length in seconds: `(frames − 1) · frame_time` (0 for one frame or none).
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.frames.saturating_sub(1) as f64 * self.frame_time
    }

    /// Values per frame (the sum of every joint's channel count).
    #[must_use]
    pub fn channel_count(&self) -> usize {
        self.channel_count
    }

    /// Frame `f`'s row of values (`f < frame_count()`).
    ///
    /// # Panics
    /// When `f` is not a frame.
    #[must_use]
    pub fn frame(&self, f: usize) -> &[f64] {
        assert!(f < self.frames, "Bvh::frame: frame {f} of {}", self.frames);
        &self.values[f * self.channel_count..][..self.channel_count]
    }

    /// A clip from its parts (what the sample maker and the tests build): `values` holds `frames` rows of
    /// `channel_count` values, the channel count being the sum of the joints' channels; `first_value` is
    /// recomputed.
    ///
    /// # Errors
    /// [`BvhErrorKind::WrongValueCount`] (line 0) when `values` does not fit; [`BvhErrorKind::BadNumber`]
    /// for a value or offset not within ±1e12, or a frame time that is not positive and finite;
    /// [`BvhErrorKind::BadHierarchy`] for a parent after its child or a channel listed twice.
    pub fn from_parts(mut joints: Vec<BvhJoint>, frame_time: f64, values: Vec<f64>) -> Result<Self, BvhError> {
        let at0 = |kind| BvhError { line: 0, column: 0, kind };
        let mut count = 0;
        for (i, j) in joints.iter_mut().enumerate() {
            if j.parent.is_some_and(|p| p >= i) {
                return Err(at0(BvhErrorKind::BadHierarchy("a parent must come before its child")));
            }
            if (1..j.channels.len()).any(|k| j.channels[..k].contains(&j.channels[k])) {
                return Err(at0(BvhErrorKind::BadHierarchy("a channel is listed twice")));
            }
            j.first_value = count;
            count += j.channels.len();
        }
        // NaN counts as too big.
        let big = |v: f64| v.is_nan() || v.abs() > crate::skeleton::MAX_COORDINATE;
        if !(frame_time.is_finite() && frame_time > 0.0)
            || values.iter().any(|v| big(*v))
            || joints.iter().any(|j| !crate::skeleton::is_coordinate(j.offset))
        {
            return Err(at0(BvhErrorKind::BadNumber(String::from("not finite"))));
        }
        let frames = values.len().checked_div(count).unwrap_or(0);
        if frames * count != values.len() {
            return Err(at0(BvhErrorKind::WrongValueCount {
                expected: count,
                found: values.len().checked_rem(count).unwrap_or(values.len()),
            }));
        }
        Ok(Self { joints, frame_time, frames, values, channel_count: count, rotations: Default::default() })
    }
}
