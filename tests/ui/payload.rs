transflex::chain! {
    pub struct Gripper {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        payload(mas = 0.5, J = -1e-3, J = 2e-3),
        payload(m = 1.0),
    }
}

transflex::chain! {
    pub struct Empty {
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        payload(),
    }
}

transflex::chain! {
    pub struct Huge {
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        payload(m = 1e300 * 1e10, inertia = f64::NAN),
    }
}

transflex::chain! {
    pub struct Tiny {
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1e-100),
        payload(m = 1e300),
    }
}

transflex::chain! {
    pub struct Early {
        payload(m = 0.5),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
    }
}

transflex::chain! {
    pub struct Heavy {
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        payload(m = 1e6),
    }
}

fn main() {}
