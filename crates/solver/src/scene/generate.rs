//! A suspension generated from a seed: `"suspension": {"count": M, "area_fraction": φ, "seed":
//! s, …}` in place of a `"vesicles"` list.
//!
//! **The region** is a square centred at `center` whose side L makes the area fraction exact:
//! every vesicle encloses the area π (lengths in R), so M π / L² = φ, L = √(M π / φ).
//!
//! **The placement** is random sequential addition (Widom, J. Chem. Phys. 44 (1966) 3888;
//! Feder, J. Theor. Biol. 87 (1980) 237): the vesicles, in an order shuffled by the seed, are
//! put one at a time at a uniformly drawn centre (far enough inside the square that the whole
//! ellipse is in it) and a uniformly drawn angle in [0°, 180°); a draw whose ellipse crosses an
//! earlier one, or comes within `min_gap` (or the pair's contact range, if larger) of it, is
//! drawn again. RSA of discs jams at a covered fraction of 0.547; ellipses of ν = 0.6 cover
//! their bounding discs only to 1/2.8, so with gaps φ ≳ 0.15 is where draws start to fail. A
//! vesicle not placed in [`MAX_DRAWS`] draws refuses the scene, naming
//! `suspension.area_fraction` and how far it got.
//!
//! **The same scene on every machine**: the draws come from SplitMix64 (Steele, Lea & Flood,
//! OOPSLA 2014), integer arithmetic seeded by `seed`, mapped to [0, 1) by the top 53 bits;
//! the geometry is IEEE arithmetic and the ellipse's cos/sin, as every start shape.
//!
//! **Classes** (`classes`; default one class, ν = 0.6 and λ = 1): each a fraction of M with its
//! own λ and ν; the counts are the fractions rounded by largest remainder (ties to the earlier
//! class), so they sum to M.

use super::SceneError;
use crate::contact::{self, ContactLaw, ContactOverrides};
use crate::curve::geometry::Geometry;
use crate::curve::shape;
use crate::curve::spectral::Spectral;
use serde::{Deserialize, Serialize};

/// Draws per vesicle before the scene is refused.
pub const MAX_DRAWS: usize = 5_000;

/// The most vesicles a generated suspension may hold (the coupled step is O(M²)).
pub const MAX_COUNT: usize = 200;

/// The largest area fraction accepted before placement is even tried: beyond the RSA jamming
/// limit of discs (0.547), which no set of ellipses with gaps reaches.
pub const MAX_AREA_FRACTION: f64 = 0.5;

/// One placed vesicle: what a [`super::suspension::Member`] of the list is made of.
#[derive(Clone, Debug, PartialEq)]
pub struct Placement {
    /// ν of its class.
    pub reduced_area: f64,
    /// Area centroid at t = 0 (R).
    pub center: [f64; 2],
    /// Long axis angle from the x-axis, degrees, in [0, 180).
    pub angle_deg: f64,
    /// λ of its class.
    pub viscosity_ratio: f64,
}

/// `"suspension"`: how to generate the vesicles.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Generator {
    /// M, the number of vesicles: 1 … [`MAX_COUNT`].
    pub count: usize,
    /// φ = M π / L², in (0, [`MAX_AREA_FRACTION`]].
    pub area_fraction: f64,
    /// The seed of the draws: the same seed, the same scene.
    pub seed: u64,
    /// Centre of the square region (R); default the origin. In a one-vesicle scene's
    /// `suspension` it is left out: the region is centred at the scene's `vesicle.center`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub center: Option<[f64; 2]>,
    /// The smallest gap (R) between two start membranes; default 0.5.
    #[serde(default = "default_gap")]
    pub min_gap: f64,
    /// The mixture; default one class (of the scene's λ and ν in a one-vesicle scene,
    /// ν = 0.6 and λ = 1 in a suspension scene).
    #[serde(default = "default_classes")]
    pub classes: Vec<Class>,
}

/// One kind of vesicle in a generated suspension.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Class {
    /// Its share of the count, in (0, 1]; the shares sum to 1.
    pub fraction: f64,
    /// λ of its vesicles; left out, the scene's `viscosity_ratio` in a one-vesicle scene
    /// (so a sweep's λ axis sets it), 1 in a suspension scene.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub viscosity_ratio: Option<f64>,
    /// ν of its vesicles; left out, the scene's `vesicle.reduced_area` in a one-vesicle scene,
    /// 0.6 in a suspension scene.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reduced_area: Option<f64>,
}

impl Class {
    /// λ, 1 where it is left out.
    pub fn lambda(&self) -> f64 {
        self.viscosity_ratio.unwrap_or(1.0)
    }

    /// ν, [`DEFAULT_REDUCED_AREA`] where it is left out.
    pub fn nu(&self) -> f64 {
        self.reduced_area.unwrap_or(DEFAULT_REDUCED_AREA)
    }
}

/// ν of a class that does not give it, in a suspension scene.
pub const DEFAULT_REDUCED_AREA: f64 = 0.6;

fn default_gap() -> f64 {
    0.5
}

fn default_classes() -> Vec<Class> {
    vec![Class {
        fraction: 1.0,
        viscosity_ratio: None,
        reduced_area: None,
    }]
}

/// SplitMix64: a 64-bit state advanced by a constant, each output a bijective mix of it.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1): the top 53 bits.
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in 0 … k − 1 (k ≥ 1), by rejection so no value is favoured.
    fn below(&mut self, k: usize) -> usize {
        let k = k as u64;
        let zone = u64::MAX - u64::MAX % k;
        loop {
            let v = self.next_u64();
            if v < zone {
                return (v % k) as usize;
            }
        }
    }
}

fn bad<T>(field: &str, message: String) -> Result<T, SceneError> {
    Err(SceneError {
        field: format!("suspension.{field}"),
        message,
    })
}

impl Generator {
    /// The centre of the region (R), the origin where it is left out.
    pub fn center(&self) -> [f64; 2] {
        self.center.unwrap_or([0.0, 0.0])
    }

    /// The side L of the square region (R): M π / L² = φ.
    pub fn side(&self) -> f64 {
        (self.count as f64 * std::f64::consts::PI / self.area_fraction).sqrt()
    }

    /// The ranges of every field; errors name `suspension.<field>`.
    pub fn validate(&self) -> Result<(), SceneError> {
        if !(1..=MAX_COUNT).contains(&self.count) {
            return bad(
                "count",
                format!("must be in 1 … {MAX_COUNT}, got {}", self.count),
            );
        }
        let phi = self.area_fraction;
        if !(phi > 0.0 && phi <= MAX_AREA_FRACTION) {
            return bad(
                "area_fraction",
                format!("must be in (0, {MAX_AREA_FRACTION}], got {phi}"),
            );
        }
        if !(self.min_gap >= 0.0 && self.min_gap.is_finite()) {
            return bad("min_gap", format!("must be ≥ 0 (R), got {}", self.min_gap));
        }
        if !self.center().iter().all(|c| c.is_finite()) {
            return bad("center", format!("must be finite, got {:?}", self.center()));
        }
        if self.classes.is_empty() {
            return bad("classes", "is empty; give at least one class".into());
        }
        for (i, c) in self.classes.iter().enumerate() {
            let in_unit = |v: f64| v > 0.0 && v <= 1.0;
            if !in_unit(c.fraction) {
                return bad(
                    &format!("classes[{i}].fraction"),
                    format!("must be in (0, 1], got {}", c.fraction),
                );
            }
            // The placement draws the class's ellipse: its ν must make one.
            if !in_unit(c.nu()) {
                return bad(
                    &format!("classes[{i}].reduced_area"),
                    format!("must be in (0, 1], got {}", c.nu()),
                );
            }
        }
        let total: f64 = self.classes.iter().map(|c| c.fraction).sum();
        if (total - 1.0).abs() > 1e-9 {
            return bad("classes", format!("fractions must sum to 1, got {total}"));
        }
        Ok(())
    }

    /// Each class's count: the fractions of M rounded by largest remainder (ties to the
    /// earlier class), summing to M. Cost O(C log C).
    pub fn class_counts(&self) -> Vec<usize> {
        let m = self.count as f64;
        let mut counts: Vec<usize> = self
            .classes
            .iter()
            .map(|c| (c.fraction * m).floor() as usize)
            .collect();
        let mut order: Vec<usize> = (0..counts.len()).collect();
        let rem = |i: usize| self.classes[i].fraction * m - counts[i] as f64;
        order.sort_by(|&a, &b| rem(b).total_cmp(&rem(a)).then(a.cmp(&b)));
        let short = self.count - counts.iter().sum::<usize>();
        for &i in order.iter().take(short) {
            counts[i] += 1;
        }
        counts
    }

    /// The vesicles, placed by random sequential addition (module docs) at the scene's N with
    /// its contact law (`contact_range` of a pair of start lengths, Ca). Errors name
    /// `suspension.area_fraction` when a vesicle cannot be placed. Cost: O(draws · M N²) at
    /// worst, O(M² + M N²) when the suspension is dilute (most draws pass the bounding-disc
    /// test).
    pub fn generate(
        &self,
        n: usize,
        capillary: f64,
        overrides: ContactOverrides,
    ) -> Result<Vec<Placement>, SceneError> {
        self.validate()?;
        let mut rng = SplitMix64(self.seed);
        // The placement order: every vesicle's class, shuffled (Fisher–Yates) so that no class
        // is placed first into the emptiest square.
        let mut kinds: Vec<usize> = self
            .class_counts()
            .iter()
            .enumerate()
            .flat_map(|(c, &k)| std::iter::repeat_n(c, k))
            .collect();
        for i in (1..kinds.len()).rev() {
            kinds.swap(i, rng.below(i + 1));
        }
        let sp = Spectral::new(n);
        let mut placed: Vec<(Placement, Geometry, f64)> = Vec::with_capacity(self.count);
        for (k, &c) in kinds.iter().enumerate() {
            match self.place(
                &self.classes[c],
                &placed,
                &mut rng,
                (&sp, capillary, overrides),
            ) {
                Some(p) => placed.push(p),
                None => {
                    return bad(
                        "area_fraction",
                        format!(
                            "{} is not reachable with min_gap {} R: {k} of {} vesicles placed, the next not in {MAX_DRAWS} draws (random sequential addition, seed {}); lower the area fraction, the gap or the count",
                            self.area_fraction, self.min_gap, self.count, self.seed
                        ),
                    );
                }
            }
        }
        Ok(placed.into_iter().map(|(m, _, _)| m).collect())
    }

    /// One vesicle of `class`, drawn until it clears every placed one; `None` after
    /// [`MAX_DRAWS`] draws.
    fn place(
        &self,
        class: &Class,
        placed: &[(Placement, Geometry, f64)],
        rng: &mut SplitMix64,
        (sp, capillary, overrides): (&Spectral, f64, ContactOverrides),
    ) -> Option<(Placement, Geometry, f64)> {
        let n = sp.len();
        // The semi-major axis: the ellipse of area π and reduced area ν has a = √q.
        let a = shape::aspect_ratio_for(class.nu()).sqrt();
        let center = self.center();
        let half = 0.5 * self.side() - a;
        if half < 0.0 {
            return None;
        }
        for _ in 0..MAX_DRAWS {
            let cx = center[0] + half * (2.0 * rng.uniform() - 1.0);
            let cy = center[1] + half * (2.0 * rng.uniform() - 1.0);
            let angle_deg = 180.0 * rng.uniform();
            let apart = |m: &Placement| (m.center[0] - cx).hypot(m.center[1] - cy);
            // Inscribed discs (radius b = 1/a: the ellipse's area is π) that overlap: the
            // ellipses cross, no curve needed. Most draws into a crowded square end here.
            if placed
                .iter()
                .any(|(m, _, a_m)| apart(m) < 1.0 / a + 1.0 / a_m)
            {
                continue;
            }
            let (x, y) = shape::ellipse(class.nu(), (cx, cy), angle_deg.to_radians(), n);
            let g = Geometry::new(&x, &y, sp);
            let clears = placed.iter().all(|(m, other, a_other)| {
                let h = |len: f64| contact::node_spacing(len, n);
                let range =
                    ContactLaw::new(h(g.length()), h(other.length()), capillary, overrides).range;
                let need = self.min_gap.max(range);
                // Bounding discs farther apart than the gap asked: clear without the curves.
                apart(m) > a + a_other + need
                    || (!contact::curves_cross(&g, other)
                        && contact::pair_gap(&g, other).distance >= need)
            });
            if clears {
                let member = Placement {
                    reduced_area: class.nu(),
                    center: [cx, cy],
                    angle_deg,
                    viscosity_ratio: class.lambda(),
                };
                return Some((member, g, a));
            }
        }
        None
    }
}

#[cfg(test)]
mod tests;
