transflex::chain! {
    pub struct Arm {
        base: fixed,
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.5),
    }
}

fn main() {}
