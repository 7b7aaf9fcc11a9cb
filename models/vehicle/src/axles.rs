//! A vehicle known by its axles alone (a weigh-in-motion record: axle loads and spacings) as
//! the unit's table: a rigid body on its axles, the axles closer than 2.1 m (BTLS's group
//! rule) on load-equalizing suspensions, standing level on the vehicle's own axle loads.
//!
//! The rigid body on three groups (steer, drive, a trailer tandem or tridem) is statically
//! indeterminate, so, as the class-9 preset does, the suspension rates are those that keep
//! the body level on the given loads: every wheel's spring and tire together sag by the same
//! static deflection, `k_susp = F_spring / (sag − F_tire/k_tire)`. The body's centre of mass
//! is the sprung loads' centroid. Equalized axles carry equal loads, so a group's axles take
//! its mean (the Auxerre model splits the rear group equally anyway). Masses, tires and
//! damping are the class-9 preset's (docs/vehicles.md): unsprung 600 kg steer and 800 kg
//! other axles (at most 30 % of an axle's load), tires 0.875 MN/m steer and 3.5 MN/m others
//! per wheel, suspension damping 5 and 10 kN·s/m per wheel; pitch inertia a uniform bar over
//! the wheelbase, roll radius of gyration 0.9 m. The sag is 6 cm (a 2 Hz suspension, the
//! EU's "air-equivalent" limit), more where a tire alone would sag as much.

use vehicle_api::TableError;

use crate::table::{Table, table_error};
use crate::{AXLES, G, VehicleParams};

/// Axles closer than this share an equalizing group (m): BTLS's classification rule.
pub const GROUP_SPACING: f64 = 2.1;

impl Table {
    /// The table of a vehicle of axle `loads` (N, from the front) `spacings` apart (m), every
    /// axle `track` wide.
    ///
    /// # Errors
    /// More than [`AXLES`] axles, or parameters the model refuses.
    pub fn weighed(loads: &[f64], spacings: &[f64], track: f64) -> Result<Table, TableError> {
        let n = loads.len();
        if !(1..=AXLES).contains(&n) || spacings.len() + 1 != n {
            return Err(TableError::key(
                "axles",
                n,
                format!("must be 1 to {AXLES}, with one spacing fewer"),
            ));
        }
        let behind: Vec<f64> = std::iter::once(0.0)
            .chain(spacings.iter().scan(0.0, |acc, s| {
                *acc += s;
                Some(*acc)
            }))
            .collect();
        let mut p = VehicleParams {
            axles: n,
            ..VehicleParams::default()
        };
        // Equalized groups: runs of axles closer than GROUP_SPACING, each on its mean load.
        let mut loads = loads.to_vec();
        let (mut start, mut number) = (0, 0);
        for end in 1..=n {
            if end < n && spacings[end - 1] < GROUP_SPACING {
                continue;
            }
            if end - start > 1 {
                number += 1;
                let mean = loads[start..end].iter().sum::<f64>() / (end - start) as f64;
                loads[start..end].fill(mean);
                p.group[start..end].fill(number);
            }
            start = end;
        }
        let mut sag: f64 = 0.06;
        for (k, load) in loads.iter().enumerate() {
            let steer = k == 0;
            p.m_axle[k] = (if steer { 600.0_f64 } else { 800.0 }).min(0.3 * load / G);
            p.k_tire[k] = if steer { 0.875e6 } else { 3.5e6 };
            p.c_susp[k] = if steer { 5e3 } else { 10e3 };
            p.c_tire[k] = 0.0;
            p.track[k] = track;
            sag = sag.max(2.0 * 0.5 * load / p.k_tire[k]);
        }
        let sprung: Vec<f64> = (0..n).map(|k| loads[k] - p.m_axle[k] * G).collect();
        let total: f64 = sprung.iter().sum();
        let xc = sprung.iter().zip(&behind).map(|(f, b)| f * b).sum::<f64>() / total;
        for k in 0..n {
            p.axle_x[k] = behind[k] - xc;
            p.k_susp[k] = 0.5 * sprung[k] / (sag - 0.5 * loads[k] / p.k_tire[k]);
        }
        p.m_body = total / G;
        let wheelbase = behind[n - 1].max(1.0);
        p.i_pitch = p.m_body * wheelbase * wheelbase / 12.0;
        p.i_roll = p.m_body * 0.9 * 0.9;
        p.validate().map_err(table_error)?;
        Ok(Table::of_params(&p, None))
    }
}
