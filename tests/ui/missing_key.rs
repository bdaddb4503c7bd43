transflex::chain! {
    pub struct Rod {
        base: fixed,
        link(E = 70e9, rho = 2700.0, l = 1.0),
    }
}

fn main() {}
