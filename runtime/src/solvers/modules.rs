// The solvers' modules, the same in every precision (included by `double.rs` and `single.rs`,
// whose `Real` they compute in).

#[path = "basis.rs"]
pub mod basis;
#[path = "chain/mod.rs"]
pub mod chain;
#[path = "float.rs"]
pub mod float;
#[path = "linalg.rs"]
pub mod linalg;
#[path = "modes.rs"]
mod modes;
#[path = "rod.rs"]
pub mod rod;
#[path = "spectrum.rs"]
pub mod spectrum;
#[path = "steady.rs"]
mod steady;
#[path = "types.rs"]
pub mod types;
