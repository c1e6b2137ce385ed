//! The coupled step of M vesicles: one linear system for every vesicle's X^{n+1} and σ^{n+1}.
//!
//! Vesicle i's equation (physics contract, "Many vesicles"; divided by β as in
//! [`crate::stepping::stepper`]), with every vesicle's geometry frozen at its own X*:
//!
//! ```text
//! A_ii z_i − Σ_{j≠i} [ (1/β) S_ij (−κ B_j X_j + T_j σ_j) + (1−λ_j) D_ij X_j ]
//!     = b_i − Σ_{j≠i} (1−λ_j) D_ij X_{h,j} + (1/β) Σ_j S_ij f_rep,j
//! ```
//!
//! z_i = [X_i^{n+1}; σ_i], A_ii and b_i the one-vesicle block system, S_ij and D_ij the single
//! and double layer of γ_j evaluated at the nodes of γ_i by the near-singular rule
//! ([`crate::potentials::near_singular`]), f_rep the repulsion ([`crate::contact`]) at X*.
//! Every other vesicle's bending, tension and double-layer velocity enter at the new time
//! level: the coupling is semi-implicit, not lagged. The system is solved by GMRES
//! ([`crate::stepping::krylov`]) preconditioned block by block with each vesicle's own LU of
//! A_ii (Quaife & Biros, J. Comput. Phys. 274 (2014) 245, §3.2), from the block-diagonal
//! solution as the first guess.
//!
//! Cost per step: M block assemblies and LUs (O(N³) each), the interaction rows of M(M−1)
//! ordered pairs (O(N²) kernels each, O(N_up N) more for near targets), and per GMRES
//! iteration O((MN)²) for the cross products: `interact` is the one function a fast
//! multipole method would replace.

use crate::contact::{self, ContactLaw, ContactOverrides};
use crate::curve::geometry::Geometry;
use crate::potentials::near_singular::{NearRows, SourceCurve};
use crate::scene::suspension::SuspensionScene;
use crate::simulation::{Failure, Prediction, Simulation, imposed_velocity};
use crate::stepping::krylov::Gmres;
use crate::stepping::stepper::{KAPPA, StepSolution, TOLERANCE};
use faer::Mat;

/// Most GMRES iterations of one coupled solve.
pub const MAX_ITERATIONS: usize = 200;

/// What one coupled step did.
#[derive(Clone, Debug)]
pub struct StepReport {
    /// GMRES iterations.
    pub iterations: usize,
    /// Whether the repulsion acted on some vesicle.
    pub repulsion: bool,
    /// Each vesicle's geometry at its new nodes.
    pub geometries: Vec<Geometry>,
}

/// What the other vesicles' equations need of vesicle j at its X*.
struct Source {
    /// Nodes.
    n: usize,
    /// Viscosity contrast.
    lambda: f64,
    /// B = ∂_s⁴ (N × N).
    bending: Mat<f64>,
    /// T (2N × N): T σ = (σ X_s)_s.
    tension: Mat<f64>,
    /// X_h (2N).
    hist: Vec<f64>,
    /// The self single layer S_jj at X* (2N × 2N), for the repulsion's own velocity.
    single: Mat<f64>,
}

impl Source {
    /// The traction jump −κ B X + T σ of the unknowns z = [X; σ] (2N). Cost 6N².
    fn force(&self, z: &[f64]) -> Vec<f64> {
        let n = self.n;
        let mut f = vec![0.0; 2 * n];
        for c in 0..n {
            let (xc, yc, sc) = (z[c], z[n + c], z[2 * n + c]);
            let b = self.bending.col_as_slice(c);
            let t = self.tension.col_as_slice(c);
            for r in 0..n {
                f[r] += -KAPPA * b[r] * xc + t[r] * sc;
                f[n + r] += -KAPPA * b[r] * yc + t[n + r] * sc;
            }
        }
        f
    }
}

/// One coupled step of every vesicle in `members` (they share Δt and order): predict, solve
/// the coupled system, then each vesicle's own settle, clock and error checks.
pub fn step(members: &mut [Simulation], scene: &SuspensionScene) -> Result<StepReport, Failure> {
    let preds: Vec<Prediction> = members
        .iter_mut()
        .map(|s| {
            let dt = s.next_dt();
            s.predict(dt)
        })
        .collect();
    let (dt, beta) = (preds[0].dt, preds[0].beta);
    let stars: Vec<Geometry> = members
        .iter()
        .zip(&preds)
        .map(|(s, p)| s.star_of(p).clone())
        .collect();
    let (blocks, sources) = assemble_blocks(members, &preds, &stars, beta);
    let t = members[0].state().t;
    let rows = interaction_rows(&stars, t)?;
    let repulsion = repulsion(members, &stars, scene);
    let rhs = right_hand_side(&blocks, &sources, &rows, repulsion.as_deref(), beta);
    let (z, iterations) = solve(members, &blocks, &sources, &rows, &rhs, beta)?;
    let mut offset = 0;
    let mut geometries = Vec::with_capacity(members.len());
    for (sim, src) in members.iter_mut().zip(&sources) {
        let zi = &z[offset..offset + 3 * src.n];
        offset += 3 * src.n;
        let sol = StepSolution {
            position: zi[..2 * src.n].to_vec(),
            tension: zi[2 * src.n..].to_vec(),
        };
        sim.settle_nodes(sol, dt, None);
        sim.advance_clock(dt);
        let s = sim.state();
        let geom = Geometry::new(&s.x, &s.y, sim.spectral());
        sim.check_errors(&geom)?;
        geometries.push(geom);
    }
    Ok(StepReport {
        iterations,
        repulsion: repulsion.is_some(),
        geometries,
    })
}

/// Each vesicle's own block system A_ii z = b_i at its X* (kept as a copy, then factorised in
/// place in its stepper as its preconditioner block), and what the others need of it.
fn assemble_blocks(
    members: &mut [Simulation],
    preds: &[Prediction],
    stars: &[Geometry],
    beta: f64,
) -> (Vec<(Mat<f64>, Vec<f64>)>, Vec<Source>) {
    let mut blocks = Vec::with_capacity(members.len());
    let mut sources = Vec::with_capacity(members.len());
    for (i, sim) in members.iter_mut().enumerate() {
        let vinf = imposed_velocity(sim.flow(), &stars[i]);
        let st = sim.stepper_mut();
        st.assemble(&stars[i], &preds[i].hist, &vinf, beta);
        blocks.push(st.assembled());
        sources.push(Source {
            n: stars[i].len(),
            lambda: st.viscosity_ratio(),
            bending: st.bending().to_owned(),
            tension: st.tension_operator().to_owned(),
            hist: preds[i].hist.clone(),
            single: st.single_layer().to_owned(),
        });
        st.factor_block();
    }
    (blocks, sources)
}

/// `rows[i][j]`: the single and double layer of γ_j at the nodes of γ_i (none for j = i). A
/// node of γ_i inside γ_j is contact. Cost: M source curves, M(M−1) row sets.
fn interaction_rows(stars: &[Geometry], t: f64) -> Result<Vec<Vec<Option<NearRows>>>, Failure> {
    let curves: Vec<SourceCurve> = stars.iter().map(SourceCurve::new).collect();
    let mut rows = Vec::with_capacity(stars.len());
    for (i, target) in stars.iter().enumerate() {
        let mut row = Vec::with_capacity(stars.len());
        for (j, curve) in curves.iter().enumerate() {
            if i == j {
                row.push(None);
                continue;
            }
            let r = curve.rows(&target.x, &target.y);
            if r.inside.iter().any(|&inside| inside) {
                return Err(Failure::Contact {
                    a: i.min(j),
                    b: i.max(j),
                    t,
                    gap: 0.0,
                });
            }
            row.push(Some(r));
        }
        rows.push(row);
    }
    Ok(rows)
}

/// The repulsion at X* ([`crate::contact::repulsion`]), x then y per vesicle; `None` where it
/// is zero everywhere (so a well-separated run is bitwise the run without it).
fn repulsion(
    members: &[Simulation],
    stars: &[Geometry],
    scene: &SuspensionScene,
) -> Option<Vec<Vec<f64>>> {
    if scene.contact.strength == 0.0 {
        return None;
    }
    let spacing: Vec<f64> = members
        .iter()
        .map(|m| contact::node_spacing(m.state().length0, m.state().x.len()))
        .collect();
    let overrides = ContactOverrides {
        range: Some(scene.contact.range),
        strength: Some(scene.contact.strength),
    };
    let law = |i: usize, j: usize| {
        ContactLaw::new(
            spacing[i],
            spacing[j],
            scene.capillary_or_zero(),
            overrides.clone(),
        )
    };
    let refs: Vec<&Geometry> = stars.iter().collect();
    let forces = contact::repulsion(&refs, law);
    let acts = forces
        .iter()
        .any(|(x, y)| x.iter().chain(y).any(|&v| v != 0.0));
    acts.then(|| {
        forces
            .into_iter()
            .map(|(x, y)| x.into_iter().chain(y).collect())
            .collect()
    })
}

/// The coupled right-hand side: each b_i, less the other vesicles' double layer of their
/// history, plus every vesicle's single layer of the repulsion (divided by β).
fn right_hand_side(
    blocks: &[(Mat<f64>, Vec<f64>)],
    sources: &[Source],
    rows: &[Vec<Option<NearRows>>],
    repulsion: Option<&[Vec<f64>]>,
    beta: f64,
) -> Vec<f64> {
    let mut rhs = Vec::new();
    for (i, (_, b)) in blocks.iter().enumerate() {
        let mut r = b.clone();
        let n2 = 2 * sources[i].n;
        for (j, src) in sources.iter().enumerate() {
            let Some(rij) = &rows[i][j] else { continue };
            if src.lambda != 1.0 {
                let d = rij.apply_double(&src.hist);
                for k in 0..n2 {
                    r[k] -= (1.0 - src.lambda) * d[k];
                }
            }
        }
        if let Some(f) = repulsion {
            for (j, fj) in f.iter().enumerate() {
                let v = match &rows[i][j] {
                    Some(rij) => rij.apply_single(fj),
                    None => mat_vec(&sources[i].single, fj),
                };
                for k in 0..n2 {
                    r[k] += v[k] / beta;
                }
            }
        }
        rhs.extend(r);
    }
    rhs
}

/// GMRES on the coupled system, preconditioned by the blocks' LUs, from the block-diagonal
/// solution. Fails if it does not converge or its solution is not finite.
fn solve(
    members: &mut [Simulation],
    blocks: &[(Mat<f64>, Vec<f64>)],
    sources: &[Source],
    rows: &[Vec<Option<NearRows>>],
    rhs: &[f64],
    beta: f64,
) -> Result<(Vec<f64>, usize), Failure> {
    let offsets: Vec<usize> = sources
        .iter()
        .scan(0, |o, s| {
            let at = *o;
            *o += 3 * s.n;
            Some(at)
        })
        .collect();
    let mut precondition = |v: &mut [f64]| {
        for (sim, (&o, s)) in members.iter_mut().zip(offsets.iter().zip(sources)) {
            sim.stepper_mut().block_solve(&mut v[o..o + 3 * s.n]);
        }
    };
    let mut z = rhs.to_vec();
    precondition(&mut z);
    let apply = |v: &[f64], w: &mut [f64]| interact(blocks, sources, rows, &offsets, beta, v, w);
    let mut gmres = Gmres::new(rhs.len(), MAX_ITERATIONS);
    let out = gmres.solve(rhs, &mut z, TOLERANCE, apply, precondition);
    if !out.converged || !z.iter().all(|v| v.is_finite()) {
        return Err(Failure::LinearSolve {
            iterations: out.iterations,
            residual: out.relative_residual,
        });
    }
    Ok((z, out.iterations))
}

/// w = A z for the coupled system: each block's own A_ii z_i, plus the other vesicles' single
/// layer of their implicit traction jump and double layer of their new positions. The one
/// place the vesicles interact: dense here, 8 N_i N_j multiply-adds per ordered pair, so
/// O((MN)²) per GMRES iteration; a fast multipole method replaces it.
fn interact(
    blocks: &[(Mat<f64>, Vec<f64>)],
    sources: &[Source],
    rows: &[Vec<Option<NearRows>>],
    offsets: &[usize],
    beta: f64,
    v: &[f64],
    w: &mut [f64],
) {
    for (i, (a, _)) in blocks.iter().enumerate() {
        let (oi, ni) = (offsets[i], sources[i].n);
        let wi = &mut w[oi..oi + 3 * ni];
        wi.fill(0.0);
        let zi = &v[oi..oi + 3 * ni];
        for c in 0..3 * ni {
            let col = a.col_as_slice(c);
            let zc = zi[c];
            for r in 0..3 * ni {
                wi[r] += col[r] * zc;
            }
        }
        for (j, src) in sources.iter().enumerate() {
            let Some(rij) = &rows[i][j] else { continue };
            let zj = &v[offsets[j]..offsets[j] + 3 * src.n];
            let s = rij.apply_single(&src.force(zj));
            for k in 0..2 * ni {
                wi[k] -= s[k] / beta;
            }
            if src.lambda != 1.0 {
                let d = rij.apply_double(&zj[..2 * src.n]);
                for k in 0..2 * ni {
                    wi[k] -= (1.0 - src.lambda) * d[k];
                }
            }
        }
    }
}

/// y = A x for a dense column-major matrix.
fn mat_vec(a: &Mat<f64>, x: &[f64]) -> Vec<f64> {
    let mut y = vec![0.0; a.nrows()];
    for c in 0..a.ncols() {
        let col = a.col_as_slice(c);
        for r in 0..a.nrows() {
            y[r] += col[r] * x[c];
        }
    }
    y
}
