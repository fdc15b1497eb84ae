//! The JS math API (exported to JavaScript), one file per anim-core module. Each function checks its
//! arguments ([`crate::args`]) and calls anim-core; nothing is computed here.

mod batch;
mod buffer;
mod bvh;
mod euler;
mod follow;
mod hermite;
mod interp;
mod matrix;
mod quat;
mod scratch;
mod skeleton;
mod track;
