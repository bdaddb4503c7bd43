transflex::chain! {
    pub struct Rod {
        base: fixed,
        link(E = 1e200, rho = 2700.0, A = 1e200, l = 1.0),
    }
}

fn main() {}
