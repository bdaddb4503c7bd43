#![allow(mixed_script_confusables, reason = "`ρ` is the point of this test")]

transflex::chain! {
    pub struct Rod {
        base: fixed,
        link(E = 70e9, rho = 2700.0, ρ = 2710.0, A = 1e-4, l = 1.0, E = 71e9),
    }
}

fn main() {}
