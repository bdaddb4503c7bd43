//! A small computer-algebra engine: canonical expressions, trigonometric rewrite rules, exact
//! differentiation, matrices, and printers for text, LaTeX and Rust.

mod diff;
mod expr;
pub mod mathml;
mod matrix;
mod planar;
mod print;
mod rules;

#[cfg(test)]
mod properties;

pub use diff::{ds, dt};
pub(crate) use expr::ExprMap;
pub use expr::{At, Expr, Field, Node, Param, Sym, release_dead_nodes};
pub use matrix::Matrix;
pub use planar::planar_dot;
pub(crate) use print::with_render_cache;
pub use print::{Emitted, RustEmitter, latex, param_letter, unicode};
pub use rules::{RULES, Rule, simplify};

/// Parses the tiny test notation `2*a*cos(b + c)^2 - d/e` (free symbols by name).
#[cfg(test)]
pub fn parse_test_expr(src: &str) -> Expr {
    struct P<'a> {
        s: &'a [u8],
        i: usize,
    }
    impl P<'_> {
        fn ws(&mut self) {
            while self.i < self.s.len() && self.s[self.i] == b' ' {
                self.i += 1;
            }
        }
        fn peek(&mut self) -> Option<u8> {
            self.ws();
            self.s.get(self.i).copied()
        }
        fn sum(&mut self) -> Expr {
            let mut acc = self.product();
            while let Some(c @ (b'+' | b'-')) = self.peek() {
                self.i += 1;
                let t = self.product();
                acc = if c == b'+' { acc + t } else { acc - t };
            }
            acc
        }
        fn product(&mut self) -> Expr {
            let mut acc = self.power();
            while let Some(c @ (b'*' | b'/')) = self.peek() {
                self.i += 1;
                let f = self.power();
                acc = if c == b'*' { acc * f } else { acc / f };
            }
            acc
        }
        fn power(&mut self) -> Expr {
            let base = self.atom();
            if self.peek() == Some(b'^') {
                self.i += 1;
                let n = self.atom().as_num().expect("integer exponent") as i32;
                return base.pow(n);
            }
            base
        }
        fn atom(&mut self) -> Expr {
            match self.peek() {
                Some(b'(') => {
                    self.i += 1;
                    let e = self.sum();
                    assert_eq!(self.peek(), Some(b')'));
                    self.i += 1;
                    e
                }
                Some(b'-') => {
                    self.i += 1;
                    -self.atom()
                }
                Some(c) if c.is_ascii_digit() => {
                    let start = self.i;
                    while self.i < self.s.len() && (self.s[self.i].is_ascii_digit() || self.s[self.i] == b'.')
                    {
                        self.i += 1;
                    }
                    Expr::num(std::str::from_utf8(&self.s[start..self.i]).unwrap().parse().unwrap())
                }
                _ => {
                    let start = self.i;
                    while self.i < self.s.len() && self.s[self.i].is_ascii_alphanumeric() {
                        self.i += 1;
                    }
                    let name = std::str::from_utf8(&self.s[start..self.i]).unwrap().to_string();
                    if self.peek() == Some(b'(') {
                        let arg = self.atom();
                        return match name.as_str() {
                            "sin" => arg.sin(),
                            "cos" => arg.cos(),
                            other => panic!("unknown function {other}"),
                        };
                    }
                    Expr::named(&name)
                }
            }
        }
    }
    let mut p = P { s: src.as_bytes(), i: 0 };
    let e = p.sum();
    assert_eq!(p.peek(), None, "trailing input in {src}");
    e
}
