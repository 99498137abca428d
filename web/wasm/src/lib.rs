//! wasm-bindgen binding of the rototrans core (to be written).
