//! A generated road: the sampled tracks and their evaluation at any x by linear
//! interpolation, which is all the FMI unit does per step (no allocation, no randomness).

use crate::error::RoadError;
use crate::params::{Method, RoadParams};
use crate::rng::NormalRng;
use crate::{recursive, spectral};

/// Sampled elevations (m, up) of one or two wheel tracks over [x_start, x_start + length].
#[derive(Debug, Clone, PartialEq)]
pub struct RoadProfile {
    params: RoadParams,
    spacing: f64,
    x_end: f64,
    tracks: Vec<Vec<f64>>,
}

/// Generates the profile described by `params` (same as [`RoadProfile::generate`]).
pub fn generate(params: &RoadParams) -> Result<RoadProfile, RoadError> {
    RoadProfile::generate(params)
}

impl RoadProfile {
    /// Validates `params` and generates every track: track t uses random stream t of `seed`.
    pub fn generate(params: &RoadParams) -> Result<Self, RoadError> {
        params.validate()?;
        let psd = params.psd();
        let spacing = params.spacing();
        let tracks = (0..params.tracks.count())
            .map(|t| {
                let mut rng = NormalRng::new(params.seed, t as u64);
                let mut z = match params.method {
                    Method::RecursiveFilter => {
                        recursive::generate(&mut rng, params.samples, psd.roughness, spacing)
                    }
                    Method::Spectral => {
                        spectral::generate(&mut rng, &psd, params.samples, params.length)
                    }
                };
                if params.detrend {
                    detrend_linear(&mut z);
                }
                z
            })
            .collect();
        Ok(Self {
            params: *params,
            spacing,
            x_end: params.x_start + params.length,
            tracks,
        })
    }

    /// The parameters the profile was generated from.
    pub fn params(&self) -> &RoadParams {
        &self.params
    }

    /// Sample spacing λ (m).
    pub fn spacing(&self) -> f64 {
        self.spacing
    }

    /// First covered position (m).
    pub fn x_start(&self) -> f64 {
        self.params.x_start
    }

    /// Last covered position x_start + length (m).
    pub fn x_end(&self) -> f64 {
        self.x_end
    }

    /// Number of tracks (1 or 2).
    pub fn track_count(&self) -> usize {
        self.tracks.len()
    }

    /// Position of sample `i` (m): x_start + iλ.
    pub fn x(&self, i: usize) -> f64 {
        self.params.x_start + i as f64 * self.spacing
    }

    /// The `samples + 1` stored elevations of `track` (m), sample i at [`RoadProfile::x`]`(i)`.
    pub fn samples(&self, track: usize) -> Result<&[f64], RoadError> {
        self.tracks
            .get(track)
            .map(Vec::as_slice)
            .ok_or(RoadError::NoSuchTrack {
                track,
                tracks: self.tracks.len(),
            })
    }

    /// The samples of `track`, `x` in sample spacings from the start, and the sample `x` is
    /// (snapped when it is one up to rounding, so that sample positions give the stored
    /// value bit for bit: the snap moves x by < 1e-15 λ relative). x outside
    /// [x_start, x_end] (or NaN) is an error.
    fn locate(&self, track: usize, x: f64) -> Result<(&[f64], f64, Option<usize>), RoadError> {
        let z = self.samples(track)?;
        let (start, end) = (self.params.x_start, self.x_end);
        if !(x >= start && x <= end) {
            return Err(RoadError::OutOfRange { x, start, end });
        }
        let u = (x - start) / self.spacing;
        let r = u.round();
        let sample = ((u - r).abs() <= 4.0 * f64::EPSILON * r.max(1.0)).then_some(r as usize);
        Ok((z, u, sample))
    }

    /// Elevation (m, up) of `track` at `x` (m) by linear interpolation; the stored sample
    /// itself at a sample position. x outside [x_start, x_end] (or NaN) is an error.
    pub fn elevation(&self, track: usize, x: f64) -> Result<f64, RoadError> {
        let (z, u, sample) = self.locate(track, x)?;
        let last = z.len() - 1;
        if let Some(r) = sample {
            return Ok(z[r.min(last)]);
        }
        let i = (u.floor() as usize).min(last - 1);
        let t = u - i as f64;
        Ok(z[i] + t * (z[i + 1] - z[i]))
    }

    /// Slope dz/dx of `track` at `x` (the profile is linear between samples): that of the
    /// segment ahead of `x` when `forward`, else of the one behind (they differ only at a
    /// sample, where the profile has a kink). x outside [x_start, x_end] is an error.
    pub fn slope(&self, track: usize, x: f64, forward: bool) -> Result<f64, RoadError> {
        let (z, u, sample) = self.locate(track, x)?;
        let i = match sample {
            Some(r) if forward => r,
            Some(r) => r.saturating_sub(1),
            None => u.floor() as usize,
        };
        let i = i.min(z.len() - 2);
        Ok((z[i + 1] - z[i]) / self.spacing)
    }

    /// [`RoadProfile::slope`] under wheel `wheel` (1…10).
    pub fn wheel_slope(&self, wheel: usize, x: f64, forward: bool) -> Result<f64, RoadError> {
        self.slope(self.params.tracks.track_of_wheel(wheel)?, x, forward)
    }

    /// Elevation under wheel `wheel` (1…10) at `x`: the track of
    /// [`Tracks::track_of_wheel`](crate::Tracks::track_of_wheel).
    pub fn wheel_elevation(&self, wheel: usize, x: f64) -> Result<f64, RoadError> {
        self.elevation(self.params.tracks.track_of_wheel(wheel)?, x)
    }
}

/// Subtracts the least-squares straight line through (j, z_j), j = 0…len−1.
pub fn detrend_linear(z: &mut [f64]) {
    let n = z.len();
    if n < 2 {
        return;
    }
    let t_mean = (n - 1) as f64 / 2.0;
    let z_mean = z.iter().sum::<f64>() / n as f64;
    let (mut stz, mut stt) = (0.0, 0.0);
    for (j, &v) in z.iter().enumerate() {
        let t = j as f64 - t_mean;
        stz += t * (v - z_mean);
        stt += t * t;
    }
    let slope = stz / stt;
    for (j, v) in z.iter_mut().enumerate() {
        *v -= z_mean + slope * (j as f64 - t_mean);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Tracks;

    #[test]
    fn slope_is_that_of_the_linear_segment() {
        let p = RoadProfile::generate(&RoadParams::default()).unwrap();
        let h = p.spacing();
        let x = p.x(10) + 0.3 * h;
        let expected = (p.elevation(0, p.x(11)).unwrap() - p.elevation(0, p.x(10)).unwrap()) / h;
        assert!((p.slope(0, x, true).unwrap() - expected).abs() <= 1e-12 * expected.abs());
        assert_eq!(p.slope(0, x, true).unwrap(), p.slope(0, x, false).unwrap());
        // At a sample the direction picks the segment.
        assert_eq!(
            p.slope(0, p.x(11), false).unwrap(),
            p.slope(0, x, true).unwrap()
        );
        assert!(p.slope(0, p.x_end() + 1.0, true).is_err());
    }

    fn both_methods() -> [RoadParams; 2] {
        let d = RoadParams {
            samples: 256,
            length: 32.0,
            x_start: -5.0,
            ..Default::default()
        };
        [
            d,
            RoadParams {
                method: Method::Spectral,
                ..d
            },
        ]
    }

    #[test]
    fn same_seed_same_bits_other_seed_other_road() {
        for p in both_methods() {
            let a = generate(&p).unwrap();
            assert_eq!(a, generate(&p).unwrap());
            let b = generate(&RoadParams { seed: 1, ..p }).unwrap();
            let differ = a.samples(0).unwrap().iter().zip(b.samples(0).unwrap());
            assert!(differ.skip(1).all(|(x, y)| x != y), "{:?}", p.method);
        }
    }

    #[test]
    fn shared_track_is_one_profile_and_track_0_is_stable() {
        for p in both_methods() {
            let one = generate(&p).unwrap();
            assert_eq!(one.track_count(), 1);
            for wheel in 1..=6 {
                assert_eq!(one.wheel_elevation(wheel, 3.3), one.elevation(0, 3.3));
            }
            assert_eq!(
                one.samples(1),
                Err(RoadError::NoSuchTrack {
                    track: 1,
                    tracks: 1
                })
            );
            let two = generate(&RoadParams {
                tracks: Tracks::Independent,
                ..p
            })
            .unwrap();
            assert_eq!(two.samples(0), one.samples(0));
            assert_ne!(two.samples(1), two.samples(0));
            assert_eq!(two.wheel_elevation(2, 3.3), two.elevation(1, 3.3));
        }
    }

    #[test]
    fn interpolation_exact_at_samples_linear_between() {
        for p in both_methods() {
            let road = generate(&p).unwrap();
            let z = road.samples(0).unwrap();
            assert_eq!(z.len(), 257);
            let scale = z.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for i in 0..z.len() {
                assert_eq!(road.elevation(0, road.x(i)).unwrap(), z[i]);
                if i + 1 < z.len() {
                    for f in [0.25, 0.5, 0.9] {
                        let x = road.x(i) + f * road.spacing();
                        let want = z[i] + f * (z[i + 1] - z[i]);
                        assert!((road.elevation(0, x).unwrap() - want).abs() < 1e-12 * scale);
                    }
                }
            }
            assert_eq!(road.elevation(0, road.x_end()).unwrap(), z[256]);
        }
    }

    #[test]
    fn out_of_range_names_x_and_the_range() {
        let road = generate(&both_methods()[0]).unwrap();
        let e = road.elevation(0, 27.5).unwrap_err();
        assert_eq!(
            e,
            RoadError::OutOfRange {
                x: 27.5,
                start: -5.0,
                end: 27.0
            }
        );
        assert_eq!(
            e.to_string(),
            "road position x = 27.5 m is outside the generated profile [-5, 27] m"
        );
        assert!(road.elevation(0, -5.000001).is_err());
        assert!(road.elevation(0, f64::NAN).is_err());
        assert!(matches!(
            road.wheel_elevation(11, 0.0),
            Err(RoadError::NoSuchWheel { wheel: 11 })
        ));
    }

    #[test]
    fn smallest_sample_counts_work() {
        for method in [Method::RecursiveFilter, Method::Spectral] {
            for samples in [2, 3] {
                let p = RoadParams {
                    method,
                    samples,
                    length: 1.0,
                    ..Default::default()
                };
                let road = generate(&p).unwrap();
                assert_eq!(road.samples(0).unwrap().len(), samples + 1);
                assert!(road.samples(0).unwrap().iter().all(|z| z.is_finite()));
                assert!(road.elevation(0, 0.7).unwrap().is_finite());
            }
        }
    }

    #[test]
    fn bad_params_are_refused_by_generate() {
        let p = RoadParams {
            samples: 1,
            ..Default::default()
        };
        assert!(matches!(
            generate(&p),
            Err(RoadError::InvalidParameter {
                name: "samples",
                ..
            })
        ));
    }

    #[test]
    fn detrend_removes_a_line_exactly() {
        let mut z: Vec<f64> = (0..11).map(|j| 0.3 - 0.02 * j as f64).collect();
        detrend_linear(&mut z);
        assert!(z.iter().all(|v| v.abs() < 1e-15));
        // Detrended tracks have zero mean and zero slope.
        let p = RoadParams {
            detrend: true,
            ..both_methods()[0]
        };
        let road = generate(&p).unwrap();
        let z = road.samples(0).unwrap();
        let mean = z.iter().sum::<f64>() / z.len() as f64;
        let slope: f64 = z
            .iter()
            .enumerate()
            .map(|(j, v)| (j as f64 - 128.0) * v)
            .sum();
        // Relative to the scale of the sums (257 terms of size max|z|·128), i.e. rounding.
        let scale = z.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(mean.abs() < 1e-14 * scale, "{mean}");
        assert!(slope.abs() < 1e-12 * scale * 128.0 * 257.0, "{slope}");
    }
}
