transflex::chain! {
    pub struct Rod {
        base: fixed,
        joint(E = 70e9),
    }
}

fn main() {}
