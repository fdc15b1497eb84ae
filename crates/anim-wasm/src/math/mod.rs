//! The JS math API (exported to JavaScript). Each function checks its arguments ([`crate::args`]) and calls
//! anim-core; nothing is computed here.

mod batch;
mod curves;
mod interp;
mod rotations;
mod track;
