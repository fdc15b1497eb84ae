//! The BVH writer: the hierarchy indented with tabs, the motion one row per line, every number in the
//! shortest form that reads back to the same `f64` (so parse → write → parse gives the same clip).

use super::Bvh;
use core::fmt::{self, Write};

impl fmt::Display for Bvh {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut children = vec![Vec::new(); self.joints.len()];
        for (i, j) in self.joints.iter().enumerate() {
            if let Some(p) = j.parent {
                children[p].push(i);
            }
        }
        f.write_str("HIERARCHY\n")?;
        for (i, j) in self.joints.iter().enumerate() {
            if j.parent.is_none() {
                self.write_joint(f, &children, i, 0)?;
            }
        }
        writeln!(f, "MOTION\nFrames: {}\nFrame Time: {}", self.frames, self.frame_time)?;
        let mut line = String::new();
        for k in 0..self.frames {
            line.clear();
            for (c, v) in self.frame(k).iter().enumerate() {
                if c > 0 {
                    line.push(' ');
                }
                write!(line, "{v}")?;
            }
            line.push('\n');
            f.write_str(&line)?;
        }
        Ok(())
    }
}

impl Bvh {
    fn write_joint(&self, f: &mut fmt::Formatter<'_>, children: &[Vec<usize>], i: usize, depth: usize) -> fmt::Result {
        let j = &self.joints[i];
        let pad = "\t".repeat(depth);
        let o = j.offset;
        if j.end_site {
            return writeln!(f, "{pad}End Site\n{pad}{{\n{pad}\tOFFSET {} {} {}\n{pad}}}", o.x, o.y, o.z);
        }
        let keyword = if j.parent.is_none() { "ROOT" } else { "JOINT" };
        writeln!(f, "{pad}{keyword} {}\n{pad}{{\n{pad}\tOFFSET {} {} {}", j.name, o.x, o.y, o.z)?;
        write!(f, "{pad}\tCHANNELS {}", j.channels.len())?;
        for c in &j.channels {
            write!(f, " {}", c.name())?;
        }
        f.write_char('\n')?;
        for &c in &children[i] {
            self.write_joint(f, children, c, depth + 1)?;
        }
        writeln!(f, "{pad}}}")
    }
}
