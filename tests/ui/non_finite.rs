transflex::chain! {
    pub struct Rod {
        base: fixed,
        link(E = 1e400, rho = 2700.0, A = 1e-4, l = 1.0 / 0.0),
    }
}

fn main() {}
