//! The `rototrans` command line (to be written).
fn main() {}
