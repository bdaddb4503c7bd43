transflex::chain! {
    pub struct Arm {
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        link fore(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.6),
    }
}

fn main() {
    let pose = transflex::Pose::new([0.0, 1.0], [100.0, 0.0]);
    // The point and the mode swapped.
    let _ = Arm::new().mode_shape(&pose, Arm::FORE.at(0.3), 0);
    // A link where the frequency goes.
    let _ = Arm::new().link_receptance(&pose, 3000.0, Arm::FORE);
}
