transflex::chain! {
    pub struct Rod {
        base: fixed,
        link(E = "70e9", rho = PI, A = 1e-4, l = 1.0),
    }
}

fn main() {}
