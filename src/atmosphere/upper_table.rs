//! The upper-atmosphere table: the diffusion equations integrated once from 86 to 1000 km and
//! held in a lazily built immutable table (`OnceLock`), interpolated by cubic Hermite
//! polynomials in ln n with the exact slopes of the equations at the nodes.

use super::constants::{AVOGADRO_PER_KMOL, Z_MAX_M};
use super::upper_diffusion::{
    heavy_rhs, heavy_step, hydrogen_rhs, hydrogen_step, Heavy, Z_H_ANCHOR_M, Z_H_START_M, Z_MIXED_M,
};
use super::upper_species::{H, MOLAR_MASS_KG_KMOL, N7_PER_M3, NH_500KM_PER_M3, N_SPECIES};
use super::upper_temperature::Z7_M;
use std::sync::OnceLock;

/// Quantities per node: ln n of the six species, ln of the total number density, ln ρ.
pub const N_QUANTITIES: usize = N_SPECIES + 2;
/// Index of ln n (total) in a node.
pub const LN_N_TOTAL: usize = N_SPECIES;
/// Index of ln ρ in a node.
pub const LN_RHO: usize = N_SPECIES + 1;

/// Node spacing (m) from 86 to 150 km and from 150 to 1000 km, and Runge-Kutta steps per
/// interval. The default spacing integrates and interpolates to better than 1e-6 in ln n (see the tests).
pub const DEFAULT_SPACING_M: (f64, f64) = (200.0, 2_000.0);
const DEFAULT_SUBSTEPS: usize = 4;

/// One table node: ln-values and their z-derivatives as seen from the interval below and from
/// the one above. They differ only at 100 km, where M0 hands over to the species' own molar
/// masses (a slope change), at 150 km, where H starts (a jump of about 1e-6 in n), and at
/// 500 km, where the H escape flux ends (a slope change of ln n_H).
#[derive(Clone, Copy, Debug)]
struct Node {
    value_below: [f64; N_QUANTITIES],
    value_above: [f64; N_QUANTITIES],
    slope_below: [f64; N_QUANTITIES],
    slope_above: [f64; N_QUANTITIES],
}

/// The tabulated upper atmosphere on two uniform grids.
#[derive(Debug)]
pub struct UpperTable {
    spacing_low_m: f64,
    spacing_high_m: f64,
    intervals_low: usize,
    nodes: Vec<Node>,
}

/// The table built with [`DEFAULT_SPACING_M`], once.
pub fn table() -> &'static UpperTable {
    static TABLE: OnceLock<UpperTable> = OnceLock::new();
    TABLE.get_or_init(|| UpperTable::build(DEFAULT_SPACING_M, DEFAULT_SUBSTEPS))
}

impl UpperTable {
    /// Integrates the diffusion equations on the grids (spacings in m; `substeps` Runge-Kutta
    /// steps per interval). The spacings must divide 86-150 km and 150-1000 km evenly and put
    /// nodes on 100 km and 500 km.
    pub fn build(spacing_m: (f64, f64), substeps: usize) -> Self {
        let (spacing_low_m, spacing_high_m) = spacing_m;
        let intervals_low = ((Z_H_START_M - Z7_M) / spacing_low_m).round() as usize;
        let intervals_high = ((Z_MAX_M - Z_H_START_M) / spacing_high_m).round() as usize;
        let n_nodes = intervals_low + intervals_high + 1;
        let z_of = |j: usize| -> f64 {
            if j <= intervals_low {
                Z7_M + j as f64 * spacing_low_m
            } else {
                Z_H_START_M + (j - intervals_low) as f64 * spacing_high_m
            }
        };

        // Pass 1: the heavy species upward from 86 km.
        let mut heavy: Vec<Heavy> = Vec::with_capacity(n_nodes);
        heavy.push(N7_PER_M3.map(f64::ln));
        for j in 0..n_nodes - 1 {
            let (z0, z1) = (z_of(j), z_of(j + 1));
            let h_m = (z1 - z0) / substeps as f64;
            let mut y = heavy[j];
            for s in 0..substeps {
                y = heavy_step(z0 + s as f64 * h_m, &y, h_m);
            }
            heavy.push(y);
        }

        // Pass 2: H from its 500 km anchor, down to 150 km and up to 1000 km.
        let mut n_h = vec![0.0; n_nodes];
        let j_anchor = intervals_low + ((Z_H_ANCHOR_M - Z_H_START_M) / spacing_high_m) as usize;
        n_h[j_anchor] = NH_500KM_PER_M3;
        for (range, dir) in [
            ((intervals_low..j_anchor).rev().collect::<Vec<_>>(), -1.0),
            ((j_anchor + 1..n_nodes).collect(), 1.0),
        ] {
            for j in range {
                let from = if dir < 0.0 { j + 1 } else { j - 1 };
                let h_m = (z_of(j) - z_of(from)) / substeps as f64;
                let (mut y, mut n) = (heavy[from], n_h[from]);
                for s in 0..substeps {
                    (y, n) = hydrogen_step(z_of(from) + s as f64 * h_m, &y, n, h_m);
                }
                n_h[j] = n;
            }
        }

        let nodes = (0..n_nodes)
            .map(|j| {
                let z_m = z_of(j);
                let side = |above: bool| {
                    let diffusive = if above { z_m + 1.0 } else { z_m - 1.0 } > Z_MIXED_M;
                    let dy = heavy_rhs(z_m, &heavy[j], diffusive);
                    let with_h = j > intervals_low || (j == intervals_low && above);
                    let (n, dn) = if with_h {
                        let with_flux = if above { z_m + 1.0 } else { z_m - 1.0 } < Z_H_ANCHOR_M;
                        (n_h[j], hydrogen_rhs(z_m, n_h[j], &heavy[j], with_flux))
                    } else {
                        (0.0, 0.0)
                    };
                    node_quantities(&heavy[j], n, &dy, dn)
                };
                let (value_below, slope_below) = side(false);
                let (value_above, slope_above) = side(true);
                Node {
                    value_below,
                    value_above,
                    slope_below,
                    slope_above,
                }
            })
            .collect();
        Self {
            spacing_low_m,
            spacing_high_m,
            intervals_low,
            nodes,
        }
    }

    /// Interpolated ln-quantity `q` (an index below [`N_QUANTITIES`]) at z, 86 km ≤ z ≤ 1000 km.
    /// For H below 150 km it returns -∞ (no hydrogen there).
    #[inline]
    pub fn ln_quantity(&self, q: usize, z_m: f64) -> f64 {
        let (j, z0_m, h_m) = self.interval(z_m);
        if q == H && z_m < Z_H_START_M {
            return f64::NEG_INFINITY;
        }
        let (a, b) = (&self.nodes[j], &self.nodes[j + 1]);
        hermite(
            (z_m - z0_m) / h_m,
            h_m,
            a.value_above[q],
            a.slope_above[q],
            b.value_below[q],
            b.slope_below[q],
        )
    }

    /// The interval holding z: its index, lower bound (m) and width (m).
    #[inline]
    fn interval(&self, z_m: f64) -> (usize, f64, f64) {
        if z_m < Z_H_START_M {
            let x = ((z_m - Z7_M) / self.spacing_low_m).max(0.0);
            let j = (x as usize).min(self.intervals_low - 1);
            (j, Z7_M + j as f64 * self.spacing_low_m, self.spacing_low_m)
        } else {
            let x = (z_m - Z_H_START_M) / self.spacing_high_m;
            let j = (x as usize).min(self.nodes.len() - self.intervals_low - 2);
            (
                self.intervals_low + j,
                Z_H_START_M + j as f64 * self.spacing_high_m,
                self.spacing_high_m,
            )
        }
    }
}

/// The node's ln-quantities and their slopes from the heavy species' ln n and slopes and the
/// H density and its slope.
fn node_quantities(
    heavy: &Heavy,
    n_h_per_m3: f64,
    dy: &Heavy,
    dn_h: f64,
) -> ([f64; N_QUANTITIES], [f64; N_QUANTITIES]) {
    let mut value = [0.0; N_QUANTITIES];
    let mut slope = [0.0; N_QUANTITIES];
    let (mut n_total, mut dn_total, mut mass, mut dmass) = (0.0, 0.0, 0.0, 0.0);
    for i in 0..5 {
        value[i] = heavy[i];
        slope[i] = dy[i];
        let n = heavy[i].exp();
        n_total += n;
        dn_total += n * dy[i];
        mass += n * MOLAR_MASS_KG_KMOL[i];
        dmass += n * dy[i] * MOLAR_MASS_KG_KMOL[i];
    }
    if n_h_per_m3 > 0.0 {
        value[H] = n_h_per_m3.ln();
        slope[H] = dn_h / n_h_per_m3;
        n_total += n_h_per_m3;
        dn_total += dn_h;
        mass += n_h_per_m3 * MOLAR_MASS_KG_KMOL[H];
        dmass += dn_h * MOLAR_MASS_KG_KMOL[H];
    } else {
        value[H] = f64::NEG_INFINITY;
    }
    value[LN_N_TOTAL] = n_total.ln();
    slope[LN_N_TOTAL] = dn_total / n_total;
    value[LN_RHO] = (mass / AVOGADRO_PER_KMOL).ln();
    slope[LN_RHO] = dmass / mass;
    (value, slope)
}

/// Cubic Hermite interpolation at t ∈ [0, 1] on an interval of width h with end values and
/// slopes (per metre).
#[inline]
fn hermite(t: f64, h_m: f64, y0: f64, m0: f64, y1: f64, m1: f64) -> f64 {
    let t2 = t * t;
    let t3 = t2 * t;
    (2.0 * t3 - 3.0 * t2 + 1.0) * y0
        + (t3 - 2.0 * t2 + t) * h_m * m0
        + (-2.0 * t3 + 3.0 * t2) * y1
        + (t3 - t2) * h_m * m1
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The default table against one with half the spacing and twice the Runge-Kutta steps per
    /// node, at all of the fine table's nodes (half of them midpoints of the default intervals,
    /// where Hermite interpolation errs most). Both integration and interpolation error must be
    /// below 1e-6 in ln n and ln ρ (measured 3e-7), far under the 1 % the upper model is checked to.
    #[test]
    fn regress_table_converged_in_spacing_and_steps() {
        let coarse = table();
        let (a, b) = DEFAULT_SPACING_M;
        let fine = UpperTable::build((a / 2.0, b / 2.0), 2 * DEFAULT_SUBSTEPS);
        let mut worst = 0.0_f64;
        for j in 0..fine.nodes.len() - 1 {
            let (_, z0_m, h_m) = fine.interval_of_node(j);
            for q in [LN_N_TOTAL, LN_RHO, 0, 1, 2, 3, 4] {
                let got = coarse.ln_quantity(q, z0_m + 1e-9 * h_m);
                let want = fine.nodes[j].value_above[q];
                worst = worst.max((got - want).abs());
            }
        }
        assert!(worst < 1e-6, "worst ln error {worst:e}");
    }

    impl UpperTable {
        fn interval_of_node(&self, j: usize) -> (usize, f64, f64) {
            if j < self.intervals_low {
                (j, Z7_M + j as f64 * self.spacing_low_m, self.spacing_low_m)
            } else {
                let k = j - self.intervals_low;
                (
                    j,
                    Z_H_START_M + k as f64 * self.spacing_high_m,
                    self.spacing_high_m,
                )
            }
        }
    }
}
