fn main() {
    let src = std::env::args().nth(1).unwrap();
    let (chain, d) = transflex_codegen::derive_source(&std::fs::read_to_string(src).unwrap()).unwrap();
    print!("{}", transflex_codegen::report::text(&chain, &d));
    let c = &d.coupled;
    let equations = &c.equations;
    for e in equations.field.iter().chain(&equations.balance).chain([&equations.tip_displacement]) {
        println!("{:?} = {:?}", e.lhs, e.rhs);
    }
    println!("{c:#?}");
}
