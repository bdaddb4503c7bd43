transflex::chain! {
    pub struct Held {
        base: spring,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
    }
}

transflex::chain! {
    pub struct Soft {
        base: spring(k = 1.0),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
    }
}

transflex::chain! {
    pub struct Fixed {
        base: fixed(k = 1e7),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
    }
}

transflex::chain! {
    pub struct Wrong {
        base: spring(stiffness = -1e7),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
    }
}

transflex::chain! {
    pub struct Negative {
        base: spring(k = -1e7),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
    }
}

fn main() {}
