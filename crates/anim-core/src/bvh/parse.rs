//! The BVH reader: a hand-written scanner that knows where it is (line and column, 1-based, in
//! characters), an explicit stack for the nesting (no recursion, so no depth can overflow it), and
//! limits checked before anything is allocated for them.

use super::{Bvh, BvhJoint, Channel};
use crate::euler::EulerOrder;
use core::fmt;
use glam::DVec3;

/// How much a file may ask for; beyond it, an error rather than gigabytes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BvhLimits {
    /// Joints, end sites included.
    pub max_joints: usize,
    /// Frames.
    pub max_frames: usize,
    /// Values in all (frames × channels).
    pub max_values: usize,
}

impl Default for BvhLimits {
    /// 1,024 joints, 1,000,000 frames, 16,000,000 values (128 MB of `f64`).
    fn default() -> Self {
        Self { max_joints: crate::skeleton::MAX_JOINTS, max_frames: 1_000_000, max_values: 16_000_000 }
    }
}

/// What is wrong with a BVH file, and where.
#[derive(Clone, Debug, PartialEq)]
pub struct BvhError {
    /// 1-based line (0 for a clip built from parts).
    pub line: usize,
    /// 1-based column, in characters (0 for a clip built from parts).
    pub column: usize,
    /// What is wrong.
    pub kind: BvhErrorKind,
}

/// The kinds of [`BvhError`].
#[derive(Clone, Debug, PartialEq)]
pub enum BvhErrorKind {
    /// Something else was expected here.
    Expected {
        /// What was expected (`"HIERARCHY"`, `"{"`, `"a number"`, …).
        expected: &'static str,
        /// What is there (`"end of file"` at the end).
        found: String,
    },
    /// A channel name that is none of the six.
    UnknownChannel(String),
    /// A value that is not a number within ±1e12 ([`crate::skeleton::MAX_COORDINATE`]), or a frame time
    /// that is not positive.
    BadNumber(String),
    /// A row of motion with the wrong count of values.
    WrongValueCount {
        /// Values per row (the channels of the hierarchy).
        expected: usize,
        /// Values on this row.
        found: usize,
    },
    /// The file ends without a `MOTION` section.
    MissingMotion,
    /// A `}` without its `{`, or the file ending inside a joint.
    Unbalanced(&'static str),
    /// More joints than [`BvhLimits::max_joints`].
    TooManyJoints(usize),
    /// More frames (or values) than [`BvhLimits`] allows.
    TooManyFrames(usize),
    /// Fewer or more rows than `Frames:` says.
    FrameCountMismatch {
        /// What `Frames:` says.
        declared: usize,
        /// Rows there are.
        found: usize,
    },
    /// A hierarchy that is not a tree, or a channel listed twice.
    BadHierarchy(&'static str),
}

impl BvhError {
    /// A stable kebab-case name of the kind (`"bvh-expected"`, `"bvh-wrong-count"`, …) for a page that
    /// words errors in its own language.
    #[must_use]
    pub fn code(&self) -> &'static str {
        match self.kind {
            BvhErrorKind::Expected { .. } => "bvh-expected",
            BvhErrorKind::UnknownChannel(_) => "bvh-unknown-channel",
            BvhErrorKind::BadNumber(_) => "bvh-not-a-number",
            BvhErrorKind::WrongValueCount { .. } => "bvh-wrong-count",
            BvhErrorKind::MissingMotion => "bvh-no-motion",
            BvhErrorKind::Unbalanced(_) => "bvh-unbalanced",
            BvhErrorKind::TooManyJoints(_) => "bvh-too-many-joints",
            BvhErrorKind::TooManyFrames(_) => "bvh-too-many-frames",
            BvhErrorKind::FrameCountMismatch { .. } => "bvh-frame-count",
            BvhErrorKind::BadHierarchy(_) => "bvh-hierarchy",
        }
    }
}

impl fmt::Display for BvhErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Expected { expected, found } => write!(f, "expected {expected}, found {found}"),
            Self::UnknownChannel(c) => {
                write!(
                    f,
                    "unknown channel {c:?} (expected one of Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation)"
                )
            }
            Self::BadNumber(s) => write!(f, "expected a number within ±1e12, found {s:?}"),
            Self::WrongValueCount { expected, found } => {
                write!(f, "this row has {found} values, the hierarchy's channels need {expected}")
            }
            Self::MissingMotion => write!(f, "the file ends without a MOTION section"),
            Self::Unbalanced(why) => write!(f, "unbalanced braces: {why}"),
            Self::TooManyJoints(max) => write!(f, "more than {max} joints"),
            Self::TooManyFrames(max) => write!(f, "more than {max} frames (or values) of motion"),
            Self::FrameCountMismatch { declared, found } => {
                write!(f, "Frames: says {declared}, the file has {found} rows")
            }
            Self::BadHierarchy(why) => write!(f, "{why}"),
        }
    }
}

impl fmt::Display for BvhError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            write!(f, "{}", self.kind)
        } else {
            write!(f, "line {}, column {}: {}", self.line, self.column, self.kind)
        }
    }
}

impl std::error::Error for BvhError {}

#[derive(Clone, Copy)]
struct Token<'a> {
    text: &'a str,
    line: usize,
    /// Byte offset of the line's start, for the column.
    line_start: usize,
    start: usize,
}

struct Scanner<'a> {
    text: &'a str,
    pos: usize,
    line: usize,
    line_start: usize,
}

impl<'a> Scanner<'a> {
    fn new(text: &'a str) -> Self {
        Self { text, pos: 0, line: 1, line_start: 0 }
    }

    fn skip_space(&mut self) {
        let b = self.text.as_bytes();
        while self.pos < b.len() {
            match b[self.pos] {
                b'\n' => {
                    self.pos += 1;
                    self.line += 1;
                    self.line_start = self.pos;
                }
                c if c.is_ascii_whitespace() => self.pos += 1,
                _ => break,
            }
        }
    }

    /// The next word, or a brace on its own.
    fn next(&mut self) -> Option<Token<'a>> {
        self.skip_space();
        let b = self.text.as_bytes();
        if self.pos >= b.len() {
            return None;
        }
        let start = self.pos;
        if matches!(b[start], b'{' | b'}') {
            self.pos += 1;
        } else {
            while self.pos < b.len() && !b[self.pos].is_ascii_whitespace() && !matches!(b[self.pos], b'{' | b'}') {
                self.pos += 1;
            }
        }
        Some(Token { text: &self.text[start..self.pos], line: self.line, line_start: self.line_start, start })
    }

    fn column(&self, t: &Token<'_>) -> usize {
        self.text[t.line_start..t.start].chars().count() + 1
    }

    fn error_at(&self, t: &Token<'_>, kind: BvhErrorKind) -> BvhError {
        BvhError { line: t.line, column: self.column(t), kind }
    }

    /// Where the scanner is (the end of file, after the last token).
    fn here(&self) -> BvhError {
        BvhError {
            line: self.line,
            column: self.text[self.line_start..self.pos].chars().count() + 1,
            kind: BvhErrorKind::MissingMotion,
        }
    }

    fn expect_token(&mut self, expected: &'static str) -> Result<Token<'a>, BvhError> {
        self.next().ok_or_else(|| BvhError {
            kind: BvhErrorKind::Expected { expected, found: String::from("end of file") },
            ..self.here()
        })
    }

    fn expect(&mut self, word: &'static str) -> Result<Token<'a>, BvhError> {
        let t = self.expect_token(word)?;
        if t.text == word {
            Ok(t)
        } else {
            Err(self.error_at(&t, BvhErrorKind::Expected { expected: word, found: quote(t.text) }))
        }
    }

    fn number(&mut self) -> Result<f64, BvhError> {
        let t = self.expect_token("a number")?;
        parse_number(t.text).ok_or_else(|| self.error_at(&t, BvhErrorKind::BadNumber(t.text.to_owned())))
    }

    fn count(&mut self, expected: &'static str) -> Result<(usize, Token<'a>), BvhError> {
        let t = self.expect_token(expected)?;
        match t.text.parse::<usize>() {
            Ok(n) => Ok((n, t)),
            Err(_) => Err(self.error_at(&t, BvhErrorKind::Expected { expected, found: quote(t.text) })),
        }
    }

    /// The rest of the keyword's line up to a `{`: a joint's name (names may hold spaces).
    fn name(&mut self, keyword: &Token<'a>) -> Result<String, BvhError> {
        let mut words = Vec::new();
        loop {
            let save = (self.pos, self.line, self.line_start);
            match self.next() {
                Some(t) if t.line == keyword.line && t.text != "{" => words.push(t.text),
                _ => {
                    (self.pos, self.line, self.line_start) = save;
                    break;
                }
            }
        }
        if words.is_empty() {
            let t = self.expect_token("a joint name")?;
            return Err(self.error_at(&t, BvhErrorKind::Expected { expected: "a joint name", found: quote(t.text) }));
        }
        Ok(words.join(" "))
    }
}

fn quote(s: &str) -> String {
    let short: String = s.chars().take(40).collect();
    format!("\"{short}\"")
}

/// A number as the file writes it (Rust's `f64` syntax, which accepts every decimal form BVH writers
/// use), finite and within ±[`crate::skeleton::MAX_COORDINATE`]; `inf`, `NaN`, `1e300` are refused.
fn parse_number(s: &str) -> Option<f64> {
    s.parse::<f64>().ok().filter(|v| v.abs() <= crate::skeleton::MAX_COORDINATE)
}

impl Bvh {
    /// Reads a BVH file with the default [`BvhLimits`].
    ///
    /// # Errors
    /// A [`BvhError`] with the line and column of the first thing wrong.
    pub fn parse(text: &str) -> Result<Self, BvhError> {
        Self::parse_with(text, &BvhLimits::default())
    }

    /// Reads a BVH file within `limits`. CRLF or LF line ends, tabs and any spacing are accepted; a
    /// UTF-8 byte-order mark is skipped; joint names run to the end of their line (or a `{`).
    ///
    /// # Errors
    /// A [`BvhError`] with the line and column of the first thing wrong: a missing keyword or brace, an
    /// unknown channel, a non-number, a row with the wrong count of values, fewer or more rows than
    /// `Frames:` declares, a missing `MOTION`, unbalanced braces, more than the limits allow.
    pub fn parse_with(text: &str, limits: &BvhLimits) -> Result<Self, BvhError> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut s = Scanner::new(text);
        s.expect("HIERARCHY")?;
        let mut joints: Vec<BvhJoint> = Vec::new();
        let mut stack: Vec<usize> = Vec::new();
        let mut channel_count = 0usize;
        loop {
            let Some(t) = s.next() else {
                if !stack.is_empty() {
                    return Err(BvhError {
                        kind: BvhErrorKind::Unbalanced("the file ends inside a joint (a '}' is missing)"),
                        ..s.here()
                    });
                }
                return Err(s.here());
            };
            let parent = stack.last().copied();
            match (t.text, parent) {
                ("MOTION", None) if !joints.is_empty() => break,
                ("ROOT", None) | ("JOINT", Some(_)) => {
                    let name = s.name(&t)?;
                    let joint = read_joint(&mut s, name, parent, false, &mut channel_count)?;
                    if joints.len() >= limits.max_joints {
                        return Err(s.error_at(&t, BvhErrorKind::TooManyJoints(limits.max_joints)));
                    }
                    stack.push(joints.len());
                    joints.push(joint);
                }
                ("End", Some(_)) => {
                    s.expect("Site")?;
                    let joint = read_joint(&mut s, String::from("End Site"), parent, true, &mut channel_count)?;
                    if joints.len() >= limits.max_joints {
                        return Err(s.error_at(&t, BvhErrorKind::TooManyJoints(limits.max_joints)));
                    }
                    joints.push(joint);
                    let close = s.expect_token("}")?;
                    if close.text != "}" {
                        return Err(
                            s.error_at(&close, BvhErrorKind::Expected { expected: "}", found: quote(close.text) })
                        );
                    }
                }
                ("}", Some(_)) => {
                    stack.pop();
                }
                ("}", None) => return Err(s.error_at(&t, BvhErrorKind::Unbalanced("a '}' with no '{' before it"))),
                (_, None) => {
                    let expected = if joints.is_empty() { "ROOT" } else { "ROOT or MOTION" };
                    return Err(s.error_at(&t, BvhErrorKind::Expected { expected, found: quote(t.text) }));
                }
                (_, Some(_)) => {
                    return Err(s.error_at(
                        &t,
                        BvhErrorKind::Expected { expected: "JOINT, End Site or }", found: quote(t.text) },
                    ));
                }
            }
        }
        s.expect("Frames:")?;
        let frames_token = s.expect_token("a frame count")?;
        // Read as u64 (and any longer run of digits as "too many"): on wasm32 a usize stops at 4e9, and
        // `Frames: 999999999999` must say "too many frames" there as natively, not "not a count".
        let digits = !frames_token.text.is_empty() && frames_token.text.bytes().all(|b| b.is_ascii_digit());
        let declared = match frames_token.text.parse::<u64>() {
            Ok(n) => n,
            Err(_) if digits => u64::MAX,
            Err(_) => {
                let found = quote(frames_token.text);
                return Err(s.error_at(&frames_token, BvhErrorKind::Expected { expected: "a frame count", found }));
            }
        };
        let too_many = declared > limits.max_frames as u64
            || declared.saturating_mul(channel_count as u64) > limits.max_values as u64;
        if too_many {
            return Err(s.error_at(&frames_token, BvhErrorKind::TooManyFrames(limits.max_frames)));
        }
        let frames = declared as usize;
        s.expect("Frame")?;
        s.expect("Time:")?;
        let ft_token = s.expect_token("a frame time")?;
        let frame_time = parse_number(ft_token.text)
            .filter(|v| *v > 0.0)
            .ok_or_else(|| s.error_at(&ft_token, BvhErrorKind::BadNumber(ft_token.text.to_owned())))?;
        let values = read_rows(&s, ft_token.line, frames, channel_count)?;
        let frames = values.len().checked_div(channel_count).unwrap_or(frames);
        Ok(Self { joints, frame_time, frames, values, channel_count, rotations: Default::default() })
    }
}

fn read_joint(
    s: &mut Scanner<'_>,
    name: String,
    parent: Option<usize>,
    end_site: bool,
    channel_count: &mut usize,
) -> Result<BvhJoint, BvhError> {
    s.expect("{")?;
    s.expect("OFFSET")?;
    let offset = DVec3::new(s.number()?, s.number()?, s.number()?);
    let mut channels = Vec::new();
    if !end_site {
        s.expect("CHANNELS")?;
        let (n, t) = s.count("a channel count")?;
        if n > 6 {
            return Err(s.error_at(
                &t,
                BvhErrorKind::Expected { expected: "a channel count from 0 to 6", found: quote(t.text) },
            ));
        }
        for _ in 0..n {
            let t = s.expect_token("a channel name")?;
            let c = Channel::from_name(t.text)
                .ok_or_else(|| s.error_at(&t, BvhErrorKind::UnknownChannel(t.text.to_owned())))?;
            if channels.contains(&c) {
                return Err(s.error_at(&t, BvhErrorKind::BadHierarchy("a channel is listed twice")));
            }
            channels.push(c);
        }
    }
    let first_value = *channel_count;
    *channel_count += channels.len();
    Ok(BvhJoint { name, parent, offset, channels, end_site, first_value })
}

/// The rows after the `Frame Time:` line: one frame per non-blank line.
fn read_rows(s: &Scanner<'_>, frame_time_line: usize, frames: usize, count: usize) -> Result<Vec<f64>, BvhError> {
    let mut values = Vec::with_capacity(frames * count);
    if count == 0 {
        return Ok(values);
    }
    // From the end of the Frame Time value to the end of its line, then line by line.
    let rest = &s.text[s.pos..];
    let mut line_no = frame_time_line;
    let mut rows = 0usize;
    let mut lines = rest.split('\n');
    if let Some(tail) = lines.next()
        && !tail.trim().is_empty()
    {
        let col = s.text[s.line_start..s.pos].chars().count() + 1 + (tail.len() - tail.trim_start().len());
        return Err(BvhError {
            line: line_no,
            column: col,
            kind: BvhErrorKind::Expected { expected: "the end of the line", found: quote(tail.trim()) },
        });
    }
    for line in lines {
        line_no += 1;
        let bytes = line.as_bytes();
        let mut i = 0;
        let mut found = 0usize;
        let mut any = false;
        while i < bytes.len() {
            while i < bytes.len() && bytes[i].is_ascii_whitespace() {
                i += 1;
            }
            if i >= bytes.len() {
                break;
            }
            let start = i;
            while i < bytes.len() && !bytes[i].is_ascii_whitespace() {
                i += 1;
            }
            if !any {
                any = true;
                if rows == frames {
                    return Err(BvhError {
                        line: line_no,
                        column: line[..start].chars().count() + 1,
                        kind: BvhErrorKind::FrameCountMismatch { declared: frames, found: frames + 1 },
                    });
                }
            }
            let column = || line[..start].chars().count() + 1;
            if found == count {
                return Err(BvhError {
                    line: line_no,
                    column: column(),
                    kind: BvhErrorKind::WrongValueCount {
                        expected: count,
                        found: found + 1 + line[i..].split_ascii_whitespace().count(),
                    },
                });
            }
            let word = &line[start..i];
            let v = parse_number(word).ok_or_else(|| BvhError {
                line: line_no,
                column: column(),
                kind: BvhErrorKind::BadNumber(word.to_owned()),
            })?;
            values.push(v);
            found += 1;
        }
        if any {
            if found != count {
                let column = line.trim_end().chars().count() + 1;
                return Err(BvhError {
                    line: line_no,
                    column,
                    kind: BvhErrorKind::WrongValueCount { expected: count, found },
                });
            }
            rows += 1;
        }
    }
    if rows != frames {
        return Err(BvhError {
            line: line_no,
            column: 1,
            kind: BvhErrorKind::FrameCountMismatch { declared: frames, found: rows },
        });
    }
    Ok(values)
}

/// The local rotation of `joint` for a row of values: its rotation channels (degrees) composed in the
/// order listed, `R = R_ch1 · R_ch2 · R_ch3` (by [`EulerOrder`] when there are three).
pub(super) fn joint_rotation(joint: &BvhJoint, row: &[f64]) -> glam::DQuat {
    let mut axes = [0u8; 3];
    let mut angles = [0.0; 3];
    let mut n = 0;
    for (k, c) in joint.channels.iter().enumerate() {
        if c.is_rotation() && n < 3 {
            axes[n] = c.axis();
            angles[n] = row[joint.first_value + k].to_radians();
            n += 1;
        }
    }
    if n == 3
        && let Some(order) = EulerOrder::new(axes, true)
    {
        return order.to_quat(angles[0], angles[1], angles[2]);
    }
    let axis = |a: u8| [DVec3::X, DVec3::Y, DVec3::Z][a as usize];
    (0..n).fold(glam::DQuat::IDENTITY, |q, k| q * glam::DQuat::from_axis_angle(axis(axes[k]), angles[k]))
}

/// The translation of `joint` for a row of values: its position channels, zero where absent.
pub(super) fn joint_translation(joint: &BvhJoint, row: &[f64]) -> DVec3 {
    let mut t = DVec3::ZERO;
    for (k, c) in joint.channels.iter().enumerate() {
        if !c.is_rotation() {
            t[c.axis() as usize] = row[joint.first_value + k];
        }
    }
    t
}
