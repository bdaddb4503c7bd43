//! Constant expressions accepted as parameter values.
//!
//! Accepted: integer and float literals (`70e9`, `2700`, `1_000.0`, with or without an `f64`
//! suffix), unary `-`, binary `+ - * /`, parentheses, and the constants of `core::f64::consts`
//! (`PI`, `TAU`, `E`, `SQRT_2`, `FRAC_PI_2`, ...) by a path ending `f64::consts::NAME`, and the
//! methods `.sqrt()` and `.powi(n)` on such values.

use syn::{BinOp, Expr, Lit, UnOp};

const CONSTS: &[(&str, f64)] = &[
    ("PI", core::f64::consts::PI),
    ("TAU", core::f64::consts::TAU),
    ("E", core::f64::consts::E),
    ("SQRT_2", core::f64::consts::SQRT_2),
    ("FRAC_1_SQRT_2", core::f64::consts::FRAC_1_SQRT_2),
    ("FRAC_PI_2", core::f64::consts::FRAC_PI_2),
    ("FRAC_PI_3", core::f64::consts::FRAC_PI_3),
    ("FRAC_PI_4", core::f64::consts::FRAC_PI_4),
    ("FRAC_PI_6", core::f64::consts::FRAC_PI_6),
    ("FRAC_PI_8", core::f64::consts::FRAC_PI_8),
    ("FRAC_1_PI", core::f64::consts::FRAC_1_PI),
    ("FRAC_2_PI", core::f64::consts::FRAC_2_PI),
    ("LN_2", core::f64::consts::LN_2),
    ("LN_10", core::f64::consts::LN_10),
];

fn unsupported(e: &Expr) -> syn::Error {
    syn::Error::new_spanned(
        e,
        "expected a number or a constant expression (literals, `+ - * /`, `core::f64::consts::*`)",
    )
}

/// The value of a constant expression.
pub fn evaluate(e: &Expr) -> syn::Result<f64> {
    match e {
        Expr::Lit(l) => match &l.lit {
            Lit::Float(f) if matches!(f.suffix(), "" | "f64") => f.base10_parse::<f64>(),
            Lit::Int(i) if matches!(i.suffix(), "" | "f64") => i.base10_parse::<f64>(),
            _ => Err(unsupported(e)),
        },
        Expr::Paren(p) => evaluate(&p.expr),
        Expr::Group(g) => evaluate(&g.expr),
        Expr::Unary(u) if matches!(u.op, UnOp::Neg(_)) => Ok(-evaluate(&u.expr)?),
        Expr::Binary(b) => {
            let (x, y) = (evaluate(&b.left)?, evaluate(&b.right)?);
            match b.op {
                BinOp::Add(_) => Ok(x + y),
                BinOp::Sub(_) => Ok(x - y),
                BinOp::Mul(_) => Ok(x * y),
                BinOp::Div(_) if y == 0.0 => Err(syn::Error::new_spanned(&b.right, "division by zero")),
                BinOp::Div(_) => Ok(x / y),
                _ => Err(unsupported(e)),
            }
        }
        Expr::Path(p) if p.qself.is_none() => {
            let segments: Vec<String> = p.path.segments.iter().map(|s| s.ident.to_string()).collect();
            let n = segments.len();
            let name = segments.last().map(String::as_str).unwrap_or("");
            let in_consts = n >= 3 && segments[n - 3] == "f64" && segments[n - 2] == "consts";
            match CONSTS.iter().find(|(k, _)| *k == name) {
                Some((_, v)) if in_consts => Ok(*v),
                _ => Err(syn::Error::new_spanned(
                    e,
                    "expected a number; named constants must be spelled `core::f64::consts::NAME`",
                )),
            }
        }
        Expr::MethodCall(m) => {
            let x = evaluate(&m.receiver)?;
            match (m.method.to_string().as_str(), m.args.len()) {
                ("sqrt", 0) => Ok(x.sqrt()),
                ("powi", 1) => {
                    let n = evaluate(&m.args[0])?;
                    if n.fract() != 0.0 || n.abs() > 64.0 {
                        return Err(syn::Error::new_spanned(&m.args[0], "expected a small integer exponent"));
                    }
                    Ok(x.powi(n as i32))
                }
                _ => Err(syn::Error::new(m.method.span(), "only `.sqrt()` and `.powi(n)` are evaluated")),
            }
        }
        _ => Err(unsupported(e)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(src: &str) -> syn::Result<f64> {
        evaluate(&syn::parse_str::<Expr>(src).unwrap())
    }

    #[test]
    fn evaluates_literals_arithmetic_and_named_constants() {
        assert_eq!(eval("70e9").unwrap(), 70e9);
        assert_eq!(eval("2.0 * 1e-4").unwrap(), 2e-4);
        assert_eq!(eval("-(3 - 1) / 4").unwrap(), -0.5);
        assert_eq!(eval("core::f64::consts::PI / 4.0").unwrap(), core::f64::consts::FRAC_PI_4);
        assert_eq!(eval("::std::f64::consts::TAU").unwrap(), core::f64::consts::TAU);
        assert_eq!(eval("2.0f64.sqrt()").unwrap(), 2f64.sqrt());
        assert_eq!(eval("10.0.powi(3)").unwrap(), 1000.0);
    }

    #[test]
    fn rejects_what_it_cannot_evaluate() {
        assert!(eval("x").is_err());
        assert!(eval("PI").is_err());
        assert!(eval("1.0 / 0.0").is_err());
        assert!(eval("\"7\"").is_err());
        assert!(eval("3u8").is_err());
    }
}
