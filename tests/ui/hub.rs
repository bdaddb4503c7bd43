transflex::chain! {
    pub struct Hubs {
        base: fixed,
        hub(m = 1.0),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        hub(m = 0.5, J = 1e-3),
        hub(m = 0.2),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        hub(mass = 0.1, Jx = 1.0),
    }
}

transflex::chain! {
    pub struct HeavyHub {
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        hub(m = 30.0),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
    }
}

fn main() {}
