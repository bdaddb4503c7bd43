transflex::chain! {
    pub struct Slider {
        base: free,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, I = 8.3e-10),
    }
}

fn main() {}
