//! The implicit step solved by GMRES, preconditioned with the LU factorisation of an earlier
//! step's system (the *anchor*), instead of forming and factorising the system every step.
//!
//! **Why.** At N = 48 the direct step spends ≈ 55 % of its time in the LU of the 3N × 3N system
//! and ≈ 30 % forming S·B and S·T (20N³ flops, `docs/step-cost.md`). Over a few steps the shape,
//! and with it the operator, changes by O(Δt): an LU of a nearby system is an excellent
//! preconditioner, so GMRES needs a few matrix-free applications of the current operator,
//! O(N²) each, where the direct solve needs ≈ 40 N³ flops.
//!
//! **The increment form.** With U = X^{n+1} − X_h the system of [`crate::stepping::stepper`] reads
//!
//! ```text
//! | P + (κ/β) S B   −(1/β) S T | |U|   | (v∞ − κ S B X_h)/β |
//! | Div              0         | |σ| = | 0                  |
//! ```
//!
//! (P X_h and Div X_h cancel). Its right-hand side is the step's own displacement, O(Δt |v|), so
//! the relative tolerance of GMRES is a tolerance on U, not on the O(1) positions: at
//! [`TOLERANCE`] = 10⁻¹⁰ one iterative solve differs from the direct one by ~10⁻¹³ R for a
//! displacement of ~5·10⁻³ R, and whole runs by 10⁻⁹–10⁻⁸ R over 30 time units, against a step
//! error of ~10⁻² R (measured: `docs/step-cost.md`).
//!
//! **The operator, matrix-free.** A [U; σ] = [P U + (1/β) S (κ B U − T σ); Div U] with
//! B U = D_s⁴ U, T σ = D_s [t_x σ, t_y σ] and Div U = t_x D_s U_x + t_y D_s U_y, five products
//! of the N × N matrix D_s with N × 2 blocks, and one product with the layer matrices [S | D]
//! that the step assembles anyway: 14 N² multiply-adds (+8 N² with D) per application, against
//! (2/3)(3N)³ for an LU.
//!
//! **The preconditioner.** The anchor's LU, rounded to single precision (it only has to be
//! near the inverse; the residual is computed in double), and turned to the shape's current
//! orientation: the system is equivariant under rotation (see `rotation` below), so a vesicle that has
//! turned by a radian since its anchor is preconditioned as well as one that has not. What
//! the turn does not capture (deformation, nodes sliding along the membrane) makes the anchor
//! stale within tens of steps: a solve that needs more than [`REFRESH_ITERATIONS`] makes the
//! next step a direct one, which becomes the new anchor.
//!
//! **Determinism.** Which system is the anchor is part of the state ([`Anchor`], saved in a
//! checkpoint): a resumed run refactorises the same anchor and continues bit for bit.

use super::Stepper;
use crate::curve::geometry::Geometry;
use crate::membrane;
use crate::stepping::krylov::Gmres;
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatMut, MatRef, Par};
use serde::{Deserialize, Serialize};

use super::{KAPPA, StepSolution};

/// GMRES stops at ‖r‖ ≤ 10⁻¹⁰ ‖b‖ of the increment system (see the module docs). A tighter
/// tolerance costs about one iteration per two decades and buys nothing the step's own error
/// does not swamp.
pub const TOLERANCE: f64 = 1e-10;

/// Arnoldi steps before the anchor is given up at once: the step is then solved directly and
/// becomes the new anchor. Rarely reached, since [`REFRESH_ITERATIONS`] refreshes the anchor
/// first; a direct solve costs about 18 iterations at N = 48 (`docs/step-cost.md`).
pub const MAX_ITERATIONS: usize = 8;

/// An iterative solve that needs more iterations than this marks the anchor stale: the next
/// step is solved directly and anchors the following ones.
pub const REFRESH_ITERATIONS: usize = 5;

/// The system whose LU preconditions the iterative steps: the frozen geometry X* it was
/// assembled at, and β. The matrix is a function of these alone, so a resumed run rebuilds it
/// exactly.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Anchor {
    /// X* of the anchor step, x then y.
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    /// β of the anchor step.
    pub beta: f64,
    /// The last iterative solve needed more than [`REFRESH_ITERATIONS`]: the next solve is
    /// direct and becomes the new anchor.
    #[serde(default)]
    pub stale: bool,
}

/// The iterative solve's workspace: GMRES, the anchor's factors, and the vectors of one solve.
/// Taken out of the stepper for a solve (its `Default` allocates nothing), so the closures GMRES
/// calls can borrow its fields apart.
#[derive(Default)]
pub(super) struct Krylov {
    gmres: Gmres,
    /// The anchor system's LU factors, rounded to single precision (column-major, 3N × 3N):
    /// valid when `ready`.
    lu32: Vec<f32>,
    ready: bool,
    /// The triangular solves' single-precision work vector (3N).
    work32: Vec<f32>,
    rhs: Vec<f64>,
    z: Vec<f64>,
    scratch: Scratch,
}

/// What one application of the operator writes.
struct Scratch {
    /// D_s applied to both coordinates at once (N × 2), twice, and [t_x σ, t_y σ].
    a: Mat<f64>,
    b: Mat<f64>,
    c: Mat<f64>,
    /// The tangent at X*.
    tx: Vec<f64>,
    ty: Vec<f64>,
    /// [f/β; −(1 − λ) U] (4N, or 2N for λ = 1): the argument of [S | D].
    layer_arg: Vec<f64>,
}

impl Default for Scratch {
    /// Empty (`Mat::new` and `Vec::new` allocate nothing).
    fn default() -> Self {
        Self {
            a: Mat::new(),
            b: Mat::new(),
            c: Mat::new(),
            tx: Vec::new(),
            ty: Vec::new(),
            layer_arg: Vec::new(),
        }
    }
}

impl Krylov {
    pub(super) fn new(n: usize, layer_cols: usize) -> Self {
        Self {
            gmres: Gmres::new(3 * n, MAX_ITERATIONS),
            lu32: vec![0.0; 9 * n * n],
            ready: false,
            work32: vec![0.0; 3 * n],
            rhs: vec![0.0; 3 * n],
            z: vec![0.0; 3 * n],
            scratch: Scratch {
                a: Mat::zeros(n, 2),
                b: Mat::zeros(n, 2),
                c: Mat::zeros(n, 2),
                tx: vec![0.0; n],
                ty: vec![0.0; n],
                layer_arg: vec![0.0; layer_cols],
            },
        }
    }
}

impl Stepper {
    /// Whether a preconditioner is held ([`Stepper::keep_as_preconditioner`]).
    pub fn has_preconditioner(&self) -> bool {
        self.krylov.ready
    }

    /// Keeps the LU factors of the last direct solve ([`Stepper::factor_and_solve`]) as the
    /// preconditioner of later steps. Cost O(1): the factors stay where they are.
    pub fn keep_as_preconditioner(&mut self) {
        assert!(
            self.factored,
            "keep_as_preconditioner: no factorisation held"
        );
        let m = 3 * self.n;
        for k in 0..m {
            let col = self.system.col_as_slice(k);
            for (d, s) in self.krylov.lu32[k * m..(k + 1) * m].iter_mut().zip(col) {
                *d = *s as f32;
            }
        }
        self.krylov.ready = true;
    }

    /// Assembles the system at `anchor`, factorises it and keeps it as the preconditioner
    /// (after a resume). Cost: one assembly, one LU and the inverse.
    pub fn factor_anchor(&mut self, anchor: &Anchor) {
        let star = Geometry::new(&anchor.x, &anchor.y, &self.spectral);
        let zeros = vec![0.0; 2 * self.n];
        self.assemble(&star, &zeros, &zeros, anchor.beta);
        self.factor();
        self.keep_as_preconditioner();
    }

    /// Solves the step at X* (`star`), X_h (`hist`), v∞(X*) (`vinf`) and β by GMRES
    /// preconditioned with the anchor's inverse turned to the shape's orientation (module
    /// docs), from the guess U₀ = X* − X_h (the extrapolated displacement) and σ₀ = `tension`
    /// (the last step's). `None` if no preconditioner is held or GMRES does not reach
    /// [`TOLERANCE`] within [`MAX_ITERATIONS`]: the caller then solves directly. Returns the
    /// solution and the iterations. Cost: the layer kernels (O(N²) evaluations), the N × N
    /// operator D_s, and per iteration 14 N² (+8 N² for λ ≠ 1) multiply-adds for the operator
    /// and 9 N² single-precision ones for the preconditioner.
    pub fn solve_preconditioned(
        &mut self,
        star: &Geometry,
        hist: &[f64],
        vinf: &[f64],
        beta: f64,
        anchor: &Anchor,
        tension: &[f64],
    ) -> Option<(StepSolution, usize)> {
        if !self.krylov.ready {
            return None;
        }
        let n = self.n;
        let (cos, sin) = rotation(anchor, star);
        self.assemble_layers(star);
        // At the nodes T and Div are D_s and the tangent (see `apply`): only D_s is formed.
        // Anti-aliased, their matrices are.
        if self.antialias.is_some() {
            self.geometry_operators(star);
        } else {
            membrane::arclength_derivative(star, &self.d_alpha, &mut self.ds);
        }
        let mut k = std::mem::take(&mut self.krylov);
        let Krylov {
            gmres,
            lu32,
            work32,
            rhs,
            z,
            scratch,
            ..
        } = &mut k;
        scratch.tx.copy_from_slice(&star.tx);
        scratch.ty.copy_from_slice(&star.ty);
        // b = [(v∞ − κ S B X_h)/β; 0].
        self.bending_apply(hist, scratch, None);
        let s = self.layers.as_ref().submatrix(0, 0, 2 * n, 2 * n);
        gemv(
            s,
            &scratch.layer_arg[..2 * n],
            &mut rhs[..2 * n],
            -1.0 / beta,
            false,
        );
        for i in 0..2 * n {
            rhs[i] += vinf[i] / beta;
        }
        rhs[2 * n..].fill(0.0);
        for i in 0..n {
            z[i] = star.x[i] - hist[i];
            z[n + i] = star.y[i] - hist[n + i];
        }
        if tension.len() == n {
            z[2 * n..].copy_from_slice(tension);
        } else {
            z[2 * n..].fill(0.0);
        }
        let perm = &self.perm;
        let out = gmres.solve(
            rhs,
            z,
            TOLERANCE,
            |v, w| self.apply(v, w, beta, scratch),
            |v| {
                // Q M⁻¹ Qᵀ v: the anchor's system turned by the angle the shape turned.
                rotate(v, n, cos, -sin);
                lu_solve(lu32, perm, v, work32);
                rotate(v, n, cos, sin);
            },
        );
        let solution = out.converged.then(|| {
            let position = (0..2 * n).map(|i| hist[i] + z[i]).collect();
            let tension = z[2 * n..].to_vec();
            (StepSolution { position, tension }, out.iterations)
        });
        self.krylov = k;
        solution
    }

    /// w = A [U; σ] of the increment system (module docs), matrix-free: one product with
    /// [S | D] and five of D_s with N × 2 blocks. At the nodes Div U = t_x D_s U_x + t_y D_s U_y
    /// reuses the bending's first product D_s U, and T σ = D_s [t_x σ, t_y σ]; anti-aliased,
    /// the matrices T and Div are applied.
    fn apply(&self, v: &[f64], w: &mut [f64], beta: f64, k: &mut Scratch) {
        let n = self.n;
        let (u, sigma) = v.split_at(2 * n);
        let (top, bottom) = w.split_at_mut(2 * n);
        // layer_arg = [κ B U − T σ; …], then scaled by 1/β, and −(1 − λ) U beside it.
        self.bending_apply(u, k, Some(&mut *bottom));
        if self.antialias.is_some() {
            gemv(
                self.tension.as_ref(),
                sigma,
                &mut k.layer_arg[..2 * n],
                -1.0,
                true,
            );
            gemv(self.div.as_ref(), u, bottom, 1.0, false);
        } else {
            let ts = k.c.as_mut();
            let (tsx, tsy) = ts.split_at_col_mut(1);
            let (tsx, tsy) = (
                tsx.col_mut(0)
                    .try_as_col_major_mut()
                    .unwrap()
                    .as_slice_mut(),
                tsy.col_mut(0)
                    .try_as_col_major_mut()
                    .unwrap()
                    .as_slice_mut(),
            );
            for i in 0..n {
                tsx[i] = k.tx[i] * sigma[i];
                tsy[i] = k.ty[i] * sigma[i];
            }
            let dst = MatMut::from_column_major_slice_mut(&mut k.layer_arg[..2 * n], n, 2);
            matmul(
                dst,
                Accum::Add,
                self.ds.as_ref(),
                k.c.as_ref(),
                -1.0,
                Par::Seq,
            );
        }
        for f in &mut k.layer_arg[..2 * n] {
            *f /= beta;
        }
        if self.lambda != 1.0 {
            let c = -(1.0 - self.lambda);
            for (d, ui) in k.layer_arg[2 * n..].iter_mut().zip(u) {
                *d = c * ui;
            }
        }
        let alpha = 0.5 * (1.0 + self.lambda);
        for (t, ui) in top.iter_mut().zip(u) {
            *t = alpha * ui;
        }
        gemv(self.layers.as_ref(), &k.layer_arg, top, 1.0, true);
    }

    /// layer_arg[..2N] = κ D_s⁴ [x; y] for a 2N vector, both coordinates at once; with
    /// `divergence` (at the nodes), also t_x D_s x + t_y D_s y into it.
    fn bending_apply(&self, xy: &[f64], k: &mut Scratch, divergence: Option<&mut [f64]>) {
        let n = self.n;
        let ds = self.ds.as_ref();
        let src = MatRef::from_column_major_slice(xy, n, 2);
        matmul(k.a.as_mut(), Accum::Replace, ds, src, 1.0, Par::Seq);
        if let Some(div) = divergence.filter(|_| self.antialias.is_none()) {
            let (dx, dy) = (k.a.col_as_slice(0), k.a.col_as_slice(1));
            for i in 0..n {
                div[i] = k.tx[i] * dx[i] + k.ty[i] * dy[i];
            }
        }
        matmul(
            k.b.as_mut(),
            Accum::Replace,
            ds,
            k.a.as_ref(),
            1.0,
            Par::Seq,
        );
        matmul(
            k.a.as_mut(),
            Accum::Replace,
            ds,
            k.b.as_ref(),
            1.0,
            Par::Seq,
        );
        let dst = MatMut::from_column_major_slice_mut(&mut k.layer_arg[..2 * n], n, 2);
        matmul(dst, Accum::Replace, ds, k.a.as_ref(), KAPPA, Par::Seq);
    }
}

/// (cos φ, sin φ) of the rotation that best maps the anchor's nodes onto `star`'s, both about
/// their node means (the least-squares angle of the Procrustes problem). The system is
/// equivariant under rotation: A(R X) = Q A(X) Qᵀ with Q = blockdiag(R on (x, y), I on σ),
/// because the Stokeslet, the stresslet and the tangent turn with the shape while B, the
/// speed |X_α| and σ do not; so Q M⁻¹ Qᵀ preconditions a turned shape as M⁻¹ did the anchor.
/// Cost O(N).
fn rotation(anchor: &Anchor, star: &Geometry) -> (f64, f64) {
    let n = star.len() as f64;
    let mean = |v: &[f64]| v.iter().sum::<f64>() / n;
    let (ax, ay, bx, by) = (
        mean(&anchor.x),
        mean(&anchor.y),
        mean(&star.x),
        mean(&star.y),
    );
    let (mut cross, mut dot) = (0.0, 0.0);
    for j in 0..star.len() {
        let (px, py) = (anchor.x[j] - ax, anchor.y[j] - ay);
        let (qx, qy) = (star.x[j] - bx, star.y[j] - by);
        cross += px * qy - py * qx;
        dot += px * qx + py * qy;
    }
    let r = cross.hypot(dot);
    if r == 0.0 {
        (1.0, 0.0)
    } else {
        (dot / r, cross / r)
    }
}

/// Turns the (x, y) blocks of a 3N vector by (cos φ, sin φ); σ is untouched.
fn rotate(v: &mut [f64], n: usize, c: f64, s: f64) {
    let (x, rest) = v.split_at_mut(n);
    for (xi, yi) in x.iter_mut().zip(&mut rest[..n]) {
        let (a, b) = (*xi, *yi);
        *xi = c * a - s * b;
        *yi = s * a + c * b;
    }
}

/// v ← (P⁻¹ L U)⁻¹ v for the LU factors with partial pivoting packed in `lu` (unit lower L
/// below the diagonal, U on and above) and the row permutation `perm` (row i of P A is row
/// perm\[i\] of A). Column-oriented substitutions, so each inner loop is a contiguous axpy.
/// Cost: (3N)² multiply-adds.
fn lu_solve(lu: &[f32], perm: &[usize], v: &mut [f64], work: &mut [f32]) {
    let m = v.len();
    for (w, &p) in work.iter_mut().zip(perm) {
        *w = v[p] as f32;
    }
    for k in 0..m {
        let col = &lu[k * m..(k + 1) * m];
        let yk = work[k];
        for (w, l) in work[k + 1..].iter_mut().zip(&col[k + 1..]) {
            *w -= l * yk;
        }
    }
    for k in (0..m).rev() {
        let col = &lu[k * m..(k + 1) * m];
        let yk = work[k] / col[k];
        work[k] = yk;
        for (w, u) in work[..k].iter_mut().zip(&col[..k]) {
            *w -= u * yk;
        }
    }
    for (vi, w) in v.iter_mut().zip(work.iter()) {
        *vi = f64::from(*w);
    }
}

/// y = c M x (or y += c M x with `add`), M column-major.
fn gemv(m: MatRef<'_, f64>, x: &[f64], y: &mut [f64], c: f64, add: bool) {
    let rows = y.len();
    let dst = MatMut::from_column_major_slice_mut(y, rows, 1);
    let src = MatRef::from_column_major_slice(x, x.len(), 1);
    let accum = if add { Accum::Add } else { Accum::Replace };
    matmul(dst, accum, m, src, c, Par::Seq);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::shape::ellipse_geometry;
    use crate::curve::spectral::Spectral;

    /// A shear-like v∞ and the step's X_h = X*: what a first-order step solves.
    fn step_inputs(g: &Geometry) -> (Vec<f64>, Vec<f64>) {
        let n = g.len();
        let hist: Vec<f64> = g.x.iter().chain(&g.y).copied().collect();
        let vinf: Vec<f64> = (0..n)
            .map(|j| 0.3 * (g.y[j] - 9.0))
            .chain((0..n).map(|j| -0.1 * (g.x[j] - 4.5)))
            .collect();
        (hist, vinf)
    }

    /// A stepper that has solved the step at the start ellipse directly and keeps it as the
    /// preconditioner, with that anchor.
    fn anchored(n: usize, lambda: f64, beta: f64) -> (Stepper, Anchor) {
        let g0 = ellipse_geometry(0.6, (4.5, 9.0), 0.3, n);
        let (h0, v0) = step_inputs(&g0);
        let mut st = Stepper::new(n, lambda);
        st.solve(&g0, &h0, &v0, beta);
        st.keep_as_preconditioner();
        let anchor = Anchor {
            x: g0.x,
            y: g0.y,
            beta,
            stale: false,
        };
        (st, anchor)
    }

    fn max_diff(a: &[f64], b: &[f64]) -> f64 {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    }

    /// A nearby shape: the anchor ellipse with modes 2 and 3 perturbed by `e`, and turned by
    /// `turn` radians about its centre.
    fn nearby(n: usize, e: f64, turn: f64) -> Geometry {
        let g = ellipse_geometry(0.6, (4.5, 9.0), 0.3, n);
        let (c, s) = (turn.cos(), turn.sin());
        let (x, y): (Vec<f64>, Vec<f64>) = (0..n)
            .map(|j| {
                let a = std::f64::consts::TAU * j as f64 / n as f64;
                let (dx, dy) = (
                    g.x[j] - 4.5 + e * (3.0 * a).cos(),
                    g.y[j] - 9.0 + e * (2.0 * a).sin(),
                );
                (4.5 + c * dx - s * dy, 9.0 + s * dx + c * dy)
            })
            .unzip();
        Geometry::new(&x, &y, &Spectral::new(n))
    }

    #[test]
    fn the_preconditioned_solve_agrees_with_the_direct_one_below_the_tolerance() {
        for lambda in [1.0, 7.0] {
            let n = 48;
            let beta = 300.0;
            let (mut st, anchor) = anchored(n, lambda, beta);
            let g = nearby(n, 1e-3, 0.0);
            let (hist, vinf) = step_inputs(&g);
            let (sol, iterations) = st
                .solve_preconditioned(&g, &hist, &vinf, beta, &anchor, &[])
                .expect("converges");
            let direct = Stepper::new(n, lambda).solve(&g, &hist, &vinf, beta);
            let displacement = max_diff(&direct.position, &hist);
            let dx = max_diff(&sol.position, &direct.position);
            let dsigma = max_diff(&sol.tension, &direct.tension);
            let sigma = direct.tension.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            eprintln!(
                "λ = {lambda}: {iterations} iterations, |ΔX| {dx:.1e} of a displacement {displacement:.1e}, |Δσ| {dsigma:.1e} of {sigma:.1e}"
            );
            assert!(iterations <= MAX_ITERATIONS);
            assert!(dx < 1e-9 * displacement, "λ = {lambda}: |ΔX| {dx:e}");
            assert!(dsigma < 1e-7 * sigma, "λ = {lambda}: |Δσ| {dsigma:e}");
        }
    }

    #[test]
    fn a_turned_shape_is_preconditioned_by_the_turned_anchor() {
        // The system is rotation-equivariant: the anchor preconditions its own shape turned by
        // a radian as well as unturned (one or two iterations from the guess).
        let n = 48;
        let beta = 300.0;
        let (mut st, anchor) = anchored(n, 1.0, beta);
        for turn in [0.0, 1.0, 2.5] {
            let g = nearby(n, 0.0, turn);
            let (hist, vinf) = step_inputs(&g);
            let (sol, iterations) = st
                .solve_preconditioned(&g, &hist, &vinf, beta, &anchor, &[])
                .expect("converges");
            let direct = Stepper::new(n, 1.0).solve(&g, &hist, &vinf, beta);
            let dx = max_diff(&sol.position, &direct.position);
            assert!(iterations <= 2, "turn {turn}: {iterations} iterations");
            assert!(dx < 1e-12, "turn {turn}: |ΔX| {dx:e}");
        }
        // Without a factorisation there is nothing to precondition with.
        let g = nearby(n, 0.0, 0.0);
        let (hist, vinf) = step_inputs(&g);
        let fresh = Stepper::new(n, 1.0).solve_preconditioned(&g, &hist, &vinf, beta, &anchor, &[]);
        assert!(fresh.is_none());
    }

    #[test]
    fn factor_anchor_rebuilds_the_preconditioner_bit_for_bit() {
        // What a resume relies on: the anchor's nodes and β give the same factors, hence the
        // same iterates, as the step that made it.
        let n = 32;
        let beta = 250.0;
        let (mut a, anchor) = anchored(n, 3.0, beta);
        let mut b = Stepper::new(n, 3.0);
        b.factor_anchor(&anchor);
        let g = nearby(n, 2e-3, 0.1);
        let (hist, vinf) = step_inputs(&g);
        let sa = a
            .solve_preconditioned(&g, &hist, &vinf, beta, &anchor, &[])
            .unwrap();
        let sb = b
            .solve_preconditioned(&g, &hist, &vinf, beta, &anchor, &[])
            .unwrap();
        assert_eq!(sa.1, sb.1);
        assert_eq!(sa.0.position, sb.0.position);
        assert_eq!(sa.0.tension, sb.0.tension);
    }
}
