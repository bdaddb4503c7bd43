//! The engine behind `transflex::chain!`: parse the declaration, validate it, derive its
//! equations symbolically, emit the solvers.
//!
//! ```text
//! tokens --parse--> ast::ChainDecl --validate--> model::Chain --derive--> derive::Derivation --emit--> tokens
//! ```
//!
//! It is an ordinary library so that every step is unit-testable and usable outside a macro.

pub mod symbolic;
