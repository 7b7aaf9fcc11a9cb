//! The road vehicle as an interface, beside the deck's `ModalDeck`.
//!
//! A vehicle in a vehicle–bridge study is its wheels: where they stand on the vehicle (axle,
//! side, distance behind the first axle, lateral arm), what they press on a flat rigid road,
//! and how the tire forces answer the road elevation and the deck deflection under each wheel
//! as time goes on. [`VehicleModel`] says that much and nothing of a vehicle's insides, so a
//! study, a unit adapter or a monolithic solver treats the HS20 truck (`truck-model`) and the
//! general rigid-body vehicle (`vehicle-model`) alike, and a new vehicle is one more
//! implementation.
//!
//! Which crate may depend on this one: every vehicle model crate; this crate knows no vehicle.
//!
//! Conventions (those of docs/CONTRACT.md): SI units; `x` along the road, `y` across it
//! (left +), fixed to the road; elevations up +, deck deflections down +, tire forces
//! compression +. A vehicle travels towards +x at a speed ≥ 0 and towards −x at a negative
//! one ([`Travel::direction`]): it is then turned around, its first axle still leading, so the
//! axles behind it stand at larger `x` and its own left side (odd wheels) at smaller `y`.
//! A wheel's place on the vehicle ([`Wheel`]) is in the vehicle's own frame, whatever the
//! direction. Wheels are numbered front to back, left before right: wheel `i` is the
//! `i`-th entry of every per-wheel slice. A per-wheel input ([`Ground`]) reads a missing entry as 0 and
//! ignores entries beyond the wheels, so a caller with a fixed number of slots (a unit's ten
//! inputs) passes its arrays whole; a per-wheel output is written for the wheels the slice
//! has room for (give it [`VehicleModel::wheel_count`] entries).
//!
//! ```
//! use vehicle_api::{Ground, Side, Travel, VehicleModel, Wheel, G};
//! /// A rigid mass on one massless wheel pair with linear tires: statics only matter here.
//! #[derive(Debug, Clone)]
//! struct Cart { z: f64, v: f64 }
//! impl VehicleModel for Cart {
//!     type Error = std::convert::Infallible;
//!     fn wheels(&self) -> Vec<Wheel> {
//!         [Side::Left, Side::Right].map(|side| Wheel {
//!             axle: 0, side, behind: 0.0, lateral: side.sign() * 0.9,
//!         }).to_vec()
//!     }
//!     fn mass(&self) -> f64 { 1000.0 }
//!     fn travel(&self) -> Travel { Travel::new(10.0, 0.0, 0.0) }
//!     fn static_wheel_loads(&self) -> Vec<f64> { vec![0.5 * 1000.0 * G; 2] }
//!     fn natural_frequencies(&self) -> Vec<f64> { vec![(2e6f64 / 1000.0).sqrt() / std::f64::consts::TAU] }
//!     fn settle(&mut self, ground: Ground<'_>) -> Result<(), Self::Error> {
//!         self.z = 0.5 * (ground.contact(0) + ground.contact(1)) - 1000.0 * G / 2e6;
//!         self.v = 0.0;
//!         Ok(())
//!     }
//!     fn step(&mut self, _t: f64, h: f64, ground: Ground<'_>) -> Result<(), Self::Error> {
//!         let r = 0.5 * (ground.contact(0) + ground.contact(1));
//!         self.v += h * (2e6 * (r - self.z) / 1000.0 - G);
//!         self.z += h * self.v;
//!         Ok(())
//!     }
//!     fn step_ramp(&mut self, t: f64, h: f64, g: Ground<'_>, _rate: Ground<'_>) -> Result<(), Self::Error> {
//!         self.step(t, h, g) // a sketch: a real model moves the ground inside the step
//!     }
//!     fn tire_forces(&self, ground: Ground<'_>, out: &mut [f64]) {
//!         for (i, f) in out.iter_mut().take(2).enumerate() {
//!             *f = (1e6 * (ground.contact(i) - self.z)).max(0.0);
//!         }
//!     }
//!     fn suspension_forces(&self, out: &mut [f64]) { self.tire_forces(Ground::FLAT, out) }
//! }
//! let mut cart = Cart { z: 0.0, v: 0.0 };
//! cart.settle(Ground::FLAT)?;
//! let mut f = [0.0; 2];
//! cart.tire_forces(Ground::FLAT, &mut f);
//! assert!((f.iter().sum::<f64>() - cart.weight()).abs() < 1e-9 * cart.weight());
//! assert_eq!(cart.axle_loads(), vec![1000.0 * G]);
//! # Ok::<(), std::convert::Infallible>(())
//! ```
#![forbid(unsafe_code)]

use std::fmt::Debug;

mod stepping;
pub mod table;
pub use stepping::{ramp, rk4, write_wheels};
pub use table::{Built, Parameter, TableError, TireDamping, VehicleTable};

/// Standard gravity (m/s²), the one every vehicle's weight is taken with.
pub const G: f64 = 9.80665;

/// How a vehicle travels, the parameters every vehicle has beside its own: a constant speed
/// along `x` from a start point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Travel {
    /// Speed along `x` (m/s): negative towards −x (opposing traffic).
    pub speed: f64,
    /// Position of the first axle at `t = 0` (m).
    pub x0: f64,
    /// Lateral offset of the vehicle's centre line (m, left +).
    pub y0: f64,
}

impl Travel {
    /// The travel at `speed` (m/s) from `x0`, `y0` (m).
    pub fn new(speed: f64, x0: f64, y0: f64) -> Self {
        Self { speed, x0, y0 }
    }

    /// `+1` towards +x (a speed ≥ 0), `−1` towards −x: the sign that turns a wheel's place on
    /// the vehicle into road coordinates, `x = front − direction·behind`,
    /// `y = y0 + direction·lateral` (a vehicle turned around about the vertical axis).
    pub fn direction(&self) -> f64 {
        direction(self.speed)
    }

    /// Road coordinates `(x, y)` (m) at time `t` of a point `behind` the first axle and
    /// `lateral` off the centre line on the vehicle (m, its own frame).
    pub fn place(&self, t: f64, behind: f64, lateral: f64) -> (f64, f64) {
        let d = self.direction();
        (self.x0 + self.speed * t - d * behind, self.y0 + d * lateral)
    }
}

/// `+1` for a speed ≥ 0 (towards +x), `−1` for a negative one (towards −x): see
/// [`Travel::direction`].
pub fn direction(speed: f64) -> f64 {
    if speed < 0.0 { -1.0 } else { 1.0 }
}

/// Which side of its axle a wheel is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// Left, `y` > 0 of the centre line.
    Left,
    /// Right.
    Right,
}

impl Side {
    /// `+1` for the left side, `−1` for the right: the sign of the lateral arm.
    pub fn sign(self) -> f64 {
        match self {
            Side::Left => 1.0,
            Side::Right => -1.0,
        }
    }
}

/// Where a wheel (a tire's contact point, or a dual pair's centre) sits on its vehicle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wheel {
    /// Axle index, 0 for the first (front) axle.
    pub axle: usize,
    /// Side of the axle.
    pub side: Side,
    /// Distance behind the first axle along the vehicle (m, ≥ 0).
    pub behind: f64,
    /// Lateral arm from the vehicle's centre line (m, left +).
    pub lateral: f64,
}

/// What the vehicle stands on, under each wheel: the road and the deck. The tire meets the
/// contact surface `road − deck` (m, up).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ground<'a> {
    /// Road elevation under each wheel (m, up).
    pub road: &'a [f64],
    /// Deck deflection under each wheel (m, down; 0 off the deck).
    pub deck: &'a [f64],
}

impl<'a> Ground<'a> {
    /// A flat rigid road at elevation 0 under every wheel.
    pub const FLAT: Ground<'static> = Ground {
        road: &[],
        deck: &[],
    };

    /// The road alone, no deck deflection.
    pub fn road(road: &'a [f64]) -> Self {
        Self { road, deck: &[] }
    }

    /// The contact surface elevation `road − deck` under wheel `i` (m, up); a missing entry
    /// reads as 0.
    pub fn contact(&self, i: usize) -> f64 {
        self.road.get(i).copied().unwrap_or(0.0) - self.deck.get(i).copied().unwrap_or(0.0)
    }

    /// The contact surface under the first `N` wheels (m, up).
    pub fn contacts<const N: usize>(&self) -> [f64; N] {
        std::array::from_fn(|i| self.contact(i))
    }
}

/// A road vehicle seen from the road: its wheels, its statics, its modes and its stepping.
///
/// Every vehicle is built valid (its constructor checks its parameters) and at rest in static
/// equilibrium on the flat road; then [`Self::settle`] puts it at rest on another surface and
/// [`Self::step`] advances it with the ground of the step's start held (zero-order hold) or,
/// through [`Self::step_ramp`], moving linearly over the step. A step never allocates and
/// returns in bounded time: a step that would need more internal work than the model allows
/// is refused with an error naming the step and the limit, and the state is then unchanged.
pub trait VehicleModel: Debug + Clone + Send + Sync + 'static {
    /// Why building, settling or stepping failed (the message names the parameter or the
    /// wheel, the time and the value).
    type Error: std::error::Error + Send + Sync + 'static;

    /// The wheels, front to back and left before right; their count is
    /// [`Self::wheel_count`].
    fn wheels(&self) -> Vec<Wheel>;

    /// Number of wheels.
    fn wheel_count(&self) -> usize {
        self.wheels().len()
    }

    /// Number of axles (the largest axle index + 1).
    fn axle_count(&self) -> usize {
        self.wheels().iter().map(|w| w.axle + 1).max().unwrap_or(0)
    }

    /// Total mass (kg), sprung and unsprung.
    fn mass(&self) -> f64;

    /// Total weight `mass · G` (N): what the static wheel loads sum to.
    fn weight(&self) -> f64 {
        self.mass() * G
    }

    /// How the vehicle travels: its speed and where it starts.
    fn travel(&self) -> Travel;

    /// Speed along `x` (m/s, negative towards −x): [`Travel::speed`].
    fn speed(&self) -> f64 {
        self.travel().speed
    }

    /// Where the vehicle starts: the first axle's `x` at `t = 0` and the centre line's `y` (m).
    fn origin(&self) -> (f64, f64) {
        let t = self.travel();
        (t.x0, t.y0)
    }

    /// Contact positions of the wheels at time `t` into `x`, `y` (m): the first axle at
    /// `x0 + speed·t`, each wheel [`Wheel::behind`] it and [`Wheel::lateral`] off the centre
    /// line `y0`, in the direction of travel ([`Travel::place`]). Allocates the layout: a
    /// model that is asked every step overrides it.
    fn wheel_positions(&self, t: f64, x: &mut [f64], y: &mut [f64]) {
        let travel = self.travel();
        for ((w, x), y) in self.wheels().iter().zip(x).zip(y) {
            (*x, *y) = travel.place(t, w.behind, w.lateral);
        }
    }

    /// Static wheel loads (N, ≥ 0) at rest on a flat rigid road, one per wheel; they sum to
    /// [`Self::weight`]. Does not change the vehicle.
    fn static_wheel_loads(&self) -> Vec<f64>;

    /// Static axle loads (N): [`Self::static_wheel_loads`] summed per axle.
    fn axle_loads(&self) -> Vec<f64> {
        let mut loads = vec![0.0; self.axle_count()];
        for (w, f) in self.wheels().iter().zip(self.static_wheel_loads()) {
            loads[w.axle] += f;
        }
        loads
    }

    /// Undamped natural frequencies (Hz, ascending) of the linear vehicle with every tire on
    /// the flat rigid road.
    fn natural_frequencies(&self) -> Vec<f64>;

    /// Puts the vehicle at rest in static equilibrium on `ground`.
    ///
    /// # Errors
    /// A non-finite elevation, or no equilibrium with the tires in compression.
    fn settle(&mut self, ground: Ground<'_>) -> Result<(), Self::Error>;

    /// Advances from `t` over `h` (s) on `ground` held over the step. On error the state is
    /// unchanged.
    ///
    /// # Errors
    /// A step that is not finite and > 0 or needs more internal work than the model's limit,
    /// a non-finite elevation, or a state that diverged.
    fn step(&mut self, t: f64, h: f64, ground: Ground<'_>) -> Result<(), Self::Error>;

    /// [`Self::step`] with the ground moving linearly over the step: `ground + rate·s` at `s`
    /// into it (an interpolated input); a zero `rate` is [`Self::step`].
    ///
    /// # Errors
    /// As [`Self::step`], and a non-finite elevation at the end of the step.
    fn step_ramp(
        &mut self,
        t: f64,
        h: f64,
        ground: Ground<'_>,
        rate: Ground<'_>,
    ) -> Result<(), Self::Error>;

    /// Tire forces (N, compression +, ≥ 0, weight included) of the current state on
    /// `ground` into `out`, one per wheel: the direct feedthrough of a ground set since the
    /// last step (on the ground of the last step, the forces at its end).
    fn tire_forces(&self, ground: Ground<'_>, out: &mut [f64]);

    /// Time rates of the tire forces (N/s) of the current state on `ground` moving at `rate`
    /// into `out` (an output derivative). The default is `None`: the model does not know them.
    fn tire_force_rates(
        &self,
        ground: Ground<'_>,
        rate: Ground<'_>,
        out: &mut [f64],
    ) -> Option<()> {
        let _ = (ground, rate, out);
        None
    }

    /// Suspension forces (N, compression +, static preload included) of the current state,
    /// one per wheel (the force between the wheel and what carries it).
    fn suspension_forces(&self, out: &mut [f64]);
}
