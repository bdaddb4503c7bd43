transflex::chain! {
    pub struct Empty {
        base: fixed,
    }
}

fn main() {}
