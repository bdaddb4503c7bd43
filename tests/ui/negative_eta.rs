transflex::chain! {
    pub struct Rod {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, eta = -0.01),
    }
}

fn main() {}
