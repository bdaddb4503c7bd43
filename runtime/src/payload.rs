//! The rigid body a chain carries at the tip of its last link.

use crate::{Error, Real};

/// A rigid body at the tip of a chain's last link (a payload, a gripper and its part): its mass
/// and its rotary inertia about its centre, which sits at the tip.
///
/// It loads the last link's tip: along the link by its inertia and its centrifugal pull, across
/// it (a bending link) by its inertia, its Coriolis force and its rotary inertia. A chain's
/// declared payload (`payload(m = …, J = …)` in `chain!`) is the one `new()` gives; a payload
/// that changes in service is set on the chain value at run time
/// (`Arm::new().with_payload(Payload::new(0.8, 2e-3)?)`): nothing is rebuilt.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Payload<T = f64> {
    /// `m_p`, kg.
    pub mass: T,
    /// `J_p`, kg m².
    pub inertia: T,
}

impl<T: Real> Payload<T> {
    /// No body: a free tip.
    pub const NONE: Payload<T> = Payload { mass: T::ZERO, inertia: T::ZERO };

    /// The payload of mass `mass` (kg) and rotary inertia `inertia` (kg m²), each finite and
    /// `>= 0` (`Err(NonFinite)` otherwise).
    pub fn new(mass: T, inertia: T) -> Result<Self, Error> {
        Payload { mass, inertia }.checked()
    }

    /// The payload itself where its mass and inertia are finite and `>= 0` (its fields are
    /// public: what a chain value carries is checked when it is set).
    #[inline]
    pub fn checked(self) -> Result<Self, Error> {
        let held = |x: T| x >= T::ZERO && x.is_finite();
        if held(self.mass) && held(self.inertia) {
            Ok(self)
        } else {
            Err(Error::NonFinite { what: "the payload (its mass and inertia must be finite and >= 0)" })
        }
    }

    /// [`Payload::checked`], and at most [`Real::HEAVIEST_BODY`] times the link it sits at the
    /// tip of: `link_mass` (`rho A l`, kg) and `link_length` (`l`, m), its inertia against
    /// `rho A l^3` (1e6 in f64, 100 in f32: a heavier body's lowest mode would lie within the
    /// spectra's resolution of zero).
    #[inline]
    pub fn checked_on(self, link_mass: T, link_length: T) -> Result<Self, Error> {
        let payload = self.checked()?;
        let limit = T::HEAVIEST_BODY * link_mass;
        if payload.mass <= limit && payload.inertia <= limit * link_length * link_length {
            Ok(payload)
        } else {
            Err(Error::NonFinite {
                what: "the payload (heavier than 1e6 times its link in f64, 100 in f32: mass against rho A l, inertia against rho A l^3)",
            })
        }
    }
}
