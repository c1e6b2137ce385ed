//! One semi-implicit time step: the 3N × 3N block system below, solved either directly (this
//! file: assembled densely and LU-factorised by faer, [`Stepper::solve`]) or by GMRES
//! preconditioned with an earlier step's LU ([`Stepper::solve_preconditioned`], in
//! `stepper/preconditioned.rs`); `resolution.linear_solver` chooses, and
//! [`crate::Simulation`] drives the choice.
//!
//! With u = β (X^{n+1} − X_h), geometry frozen at X* (physics contract, "Method"):
//!
//! ((1+λ)/2) u − (1−λ) D*\[u\] = v∞(X*) + S*\[−κ B* X^{n+1} + T* σ\],   Div*(X^{n+1}) = Div*(X_h),
//!
//! where B = ∂_s⁴, T σ = (σ X_s)_s, Div v = X_s·v_s, all at X*. The two schemes differ only in
//! (β, X_h, X*):
//! - order 1 (Veerapaneni et al. 2009, eq. 28; Rahimian et al. 2010): β = 1/Δt, X_h = X* = X^n;
//! - order 2 (SBDF2): β = 3/(2Δt), X_h = (4X^n − X^{n−1})/3, X* = 2X^n − X^{n−1}.
//!
//! Writing P = ((1+λ)/2) I − (1−λ) D*, the unknowns [X^{n+1}; σ] (3N) solve
//!
//! | P + (κ/β) S* B*   −(1/β) S* T* | |X^{n+1}|   | P X_h + v∞(X*)/β |
//! | Div*               0           | |σ      | = | Div* X_h         |
//!
//! For λ = 1, P = I: no double-layer matrix is built and no D term is formed.

use crate::curve::antialias::AntiAlias;
use crate::curve::geometry::Geometry;
use crate::curve::spectral::Spectral;
use crate::membrane;
use crate::potentials::double_layer;
use crate::potentials::log_quadrature::LogQuadrature;
use crate::potentials::single_layer;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::linalg::matmul::matmul;
use faer::prelude::ReborrowMut;
use faer::{Accum, Mat, MatMut, MatRef, Par};

mod block;
mod preconditioned;

pub use preconditioned::{Anchor, MAX_ITERATIONS, REFRESH_ITERATIONS, TOLERANCE};

/// Bending modulus κ: 1 in the contract's units.
pub const KAPPA: f64 = 1.0;

/// Preallocated operators and workspace for one resolution and one viscosity contrast.
pub struct Stepper {
    n: usize,
    lambda: f64,
    spectral: Spectral,
    d_alpha: Vec<f64>,
    quad: LogQuadrature,
    /// The layer matrices side by side, [S | D] (2N × 4N; D only when λ ≠ 1), so the
    /// matrix-free step applies both in one product.
    layers: Mat<f64>,
    system: Mat<f64>,
    rhs: Mat<f64>,
    /// Per-step N × N workspace: D_s, D_s², B = D_s⁴, and T's blocks D_s diag(t_x), D_s diag(t_y).
    ds: Mat<f64>,
    ds2: Mat<f64>,
    bending: Mat<f64>,
    /// T = [D_s diag(t_x); D_s diag(t_y)] (2N × N).
    tension: Mat<f64>,
    /// Div = [diag(t_x) D_s, diag(t_y) D_s] (N × 2N; anti-aliased: R diag(P t) P D_s).
    div: Mat<f64>,
    /// Products formed on an upsampled grid ([`crate::curve::antialias`]); `None`: at the nodes.
    antialias: Option<AntiAlias>,
    /// Dα as a matrix, and the N × N multiplication matrices of the anti-aliased path.
    d_alpha_mat: Mat<f64>,
    mult: [Mat<f64>; 3],
    perm: Vec<usize>,
    perm_inv: Vec<usize>,
    buffer: MemBuffer,
    /// `system` holds the LU factors of an assembled system (with `perm`, `perm_inv`).
    factored: bool,
    /// Workspace of the preconditioned iterative solve ([`Stepper::solve_preconditioned`]).
    krylov: preconditioned::Krylov,
}

/// The solution of one step.
pub struct StepSolution {
    /// X^{n+1}, x then y (2N).
    pub position: Vec<f64>,
    /// Tension σ^{n+1} (N), of the form f = −κX_ssss + (σX_s)_s.
    pub tension: Vec<f64>,
}

impl Stepper {
    /// Workspace for N nodes and viscosity contrast λ. Memory: 14N² doubles (S, the 3N system,
    /// Dα), +4N² with a double layer, and about 5N² of temporaries per step.
    pub fn new(n: usize, lambda: f64) -> Self {
        Self::with_antialias(n, lambda, 1)
    }

    /// As [`Stepper::new`], with the geometry's products formed on `rate`·N points
    /// ([`crate::curve::antialias`]; 1: at the nodes). Extra cost per step with rate r > 1:
    /// 3 products of 2rN³ flops and 4 of 2N³, against ≈ 20N³ for the rest of the assembly.
    pub fn with_antialias(n: usize, lambda: f64, rate: usize) -> Self {
        let spectral = Spectral::new(n);
        let d_alpha = spectral.derivative_matrix();
        let m = 3 * n;
        let d_alpha_mat = Mat::from_fn(n, n, |j, k| d_alpha[j * n + k]);
        let req = factor::lu_in_place_scratch::<usize, f64>(m, m, Par::Seq, Default::default())
            .or(solve::solve_in_place_scratch::<usize, f64>(m, 1, Par::Seq));
        Self {
            n,
            lambda,
            spectral,
            d_alpha,
            quad: LogQuadrature::new(n),
            layers: Mat::zeros(2 * n, if lambda != 1.0 { 4 * n } else { 2 * n }),
            system: Mat::zeros(m, m),
            rhs: Mat::zeros(m, 1),
            ds: Mat::zeros(n, n),
            ds2: Mat::zeros(n, n),
            bending: Mat::zeros(n, n),
            tension: Mat::zeros(2 * n, n),
            div: Mat::zeros(n, 2 * n),
            antialias: (rate > 1).then(|| AntiAlias::new(n, rate)),
            d_alpha_mat,
            mult: [Mat::zeros(n, n), Mat::zeros(n, n), Mat::zeros(n, n)],
            perm: vec![0; m],
            perm_inv: vec![0; m],
            buffer: MemBuffer::new(req),
            factored: false,
            krylov: preconditioned::Krylov::new(n, if lambda != 1.0 { 4 * n } else { 2 * n }),
        }
    }

    /// The FFT plans of this resolution.
    pub fn spectral(&self) -> &Spectral {
        &self.spectral
    }

    /// Whether a double-layer operator is part of the model (λ ≠ 1).
    pub fn has_double_layer(&self) -> bool {
        self.lambda != 1.0
    }

    /// Assembles the 3N × 3N system and its right-hand side (see the module docs).
    /// `star` is the frozen geometry X*, `hist` is X_h (x then y), `vinf` is v∞(X*).
    /// Cost: S and D kernels O(N²); B = D_s⁴ 4N³ flops; S·B and S·T 16N³ flops.
    pub fn assemble(&mut self, star: &Geometry, hist: &[f64], vinf: &[f64], beta: f64) {
        self.assemble_layers(star);
        self.assemble_system(star, hist, vinf, beta);
    }

    /// The layer-potential matrices at X*: S always, D only when λ ≠ 1. Cost O(N²) kernel
    /// evaluations (N² logarithms for S).
    pub fn assemble_layers(&mut self, star: &Geometry) {
        let n2 = 2 * self.n;
        let mut layers = self.layers.as_mut();
        single_layer::assemble(
            star,
            &self.quad,
            layers.rb_mut().submatrix_mut(0, 0, n2, n2),
        );
        if self.lambda != 1.0 {
            double_layer::assemble(star, layers.submatrix_mut(0, n2, n2, n2));
        }
    }

    /// The block system from the layer matrices of [`Stepper::assemble_layers`]: B = D_s⁴,
    /// S·B, S·T, Div, P and the right-hand side. Cost ≈ 20N³ flops (matrix products).
    pub fn assemble_system(&mut self, star: &Geometry, hist: &[f64], vinf: &[f64], beta: f64) {
        let n = self.n;
        self.factored = false;
        self.geometry_operators(star);
        membrane::bending_matrix(&self.ds, &mut self.ds2, &mut self.bending);
        let bending = &self.bending;
        let mut a = self.system.as_mut();
        let s = self.layers.as_ref().submatrix(0, 0, 2 * n, 2 * n);
        // Top-left: (κ/β) S·blockdiag(B, B), one N-column block at a time.
        for blk in 0..2 {
            let dst = a.rb_mut().submatrix_mut(0, blk * n, 2 * n, n);
            matmul(
                dst,
                Accum::Replace,
                s.submatrix(0, blk * n, 2 * n, n),
                bending.as_ref(),
                KAPPA / beta,
                Par::Seq,
            );
        }
        let tension_x = self.tension.as_ref().submatrix(0, 0, n, n);
        let tension_y = self.tension.as_ref().submatrix(n, 0, n, n);
        let mut top_right = a.rb_mut().submatrix_mut(0, 2 * n, 2 * n, n);
        matmul(
            top_right.rb_mut(),
            Accum::Replace,
            s.submatrix(0, 0, 2 * n, n),
            tension_x,
            -1.0 / beta,
            Par::Seq,
        );
        matmul(
            top_right.rb_mut(),
            Accum::Add,
            s.submatrix(0, n, 2 * n, n),
            tension_y,
            -1.0 / beta,
            Par::Seq,
        );
        // Bottom: Div = [diag(t_x) D_s, diag(t_y) D_s, 0].
        a.rb_mut()
            .submatrix_mut(2 * n, 0, n, 2 * n)
            .copy_from(self.div.as_ref());
        a.rb_mut().submatrix_mut(2 * n, 2 * n, n, n).fill(0.0);
        // P on the top-left block, and P X_h into the right-hand side.
        let alpha = 0.5 * (1.0 + self.lambda);
        for i in 0..2 * n {
            a[(i, i)] += alpha;
            self.rhs[(i, 0)] = alpha * hist[i] + vinf[i] / beta;
        }
        if self.lambda != 1.0 {
            let c = 1.0 - self.lambda;
            let d = self.layers.as_ref().submatrix(0, 2 * n, 2 * n, 2 * n);
            for j in 0..2 * n {
                let (mut col, dcol) = (a.rb_mut().col_mut(j), d.col(j));
                for i in 0..2 * n {
                    col[i] -= c * dcol[i];
                }
            }
            let h = faer::MatRef::from_column_major_slice(hist, 2 * n, 1);
            let top = self.rhs.as_mut().submatrix_mut(0, 0, 2 * n, 1);
            matmul(top, Accum::Add, d, h, -c, Par::Seq);
        }
        let h = faer::MatRef::from_column_major_slice(hist, 2 * n, 1);
        let bottom = self.rhs.as_mut().submatrix_mut(2 * n, 0, n, 1);
        matmul(bottom, Accum::Replace, self.div.as_ref(), h, 1.0, Par::Seq);
    }

    /// D_s, the tension blocks D_s diag(t) and the divergence blocks diag(t) D_s at X*, at the
    /// nodes or anti-aliased ([`crate::curve::antialias`]). Cost O(N²) at the nodes; anti-aliased
    /// 3 products R diag(·) P (2N²M flops each) and 5 N × N products (2N³ each).
    fn geometry_operators(&mut self, star: &Geometry) {
        let n = self.n;
        let Some(aa) = self.antialias.as_mut() else {
            membrane::arclength_derivative(star, &self.d_alpha, &mut self.ds);
            for k in 0..n {
                let d = self.ds.col_as_slice(k);
                let tcol = self.tension.col_as_slice_mut(k);
                for j in 0..n {
                    tcol[j] = d[j] * star.tx[k];
                    tcol[n + j] = d[j] * star.ty[k];
                }
                let dx = self.div.col_as_slice_mut(k);
                for j in 0..n {
                    dx[j] = star.tx[j] * d[j];
                }
                let dy = self.div.col_as_slice_mut(n + k);
                for j in 0..n {
                    dy[j] = star.ty[j] * d[j];
                }
            }
            return;
        };
        // 1/|X_α| and t on the fine grid, from the interpolant of X_α.
        let (xa, ya) = (aa.up(&star.xa), aa.up(&star.ya));
        let w: Vec<f64> = xa.iter().zip(&ya).map(|(a, b)| a.hypot(*b)).collect();
        let inv: Vec<f64> = w.iter().map(|w| 1.0 / w).collect();
        let tx: Vec<f64> = xa.iter().zip(&w).map(|(a, w)| a / w).collect();
        let ty: Vec<f64> = ya.iter().zip(&w).map(|(a, w)| a / w).collect();
        let [m_inv, m_tx, m_ty] = &mut self.mult;
        aa.multiplication(&inv, m_inv);
        aa.multiplication(&tx, m_tx);
        aa.multiplication(&ty, m_ty);
        let mm = |dst: MatMut<'_, f64>, l: MatRef<'_, f64>, r: MatRef<'_, f64>| {
            matmul(dst, Accum::Replace, l, r, 1.0, Par::Seq)
        };
        mm(self.ds.as_mut(), m_inv.as_ref(), self.d_alpha_mat.as_ref());
        let (ds, t, d) = (self.ds.as_ref(), self.tension.as_mut(), self.div.as_mut());
        let (tx_block, ty_block) = t.split_at_row_mut(n);
        mm(tx_block, ds, m_tx.as_ref());
        mm(ty_block, ds, m_ty.as_ref());
        let (dx_block, dy_block) = d.split_at_col_mut(n);
        mm(dx_block, m_tx.as_ref(), ds);
        mm(dy_block, m_ty.as_ref(), ds);
    }

    /// Factorises the assembled system in place (LU with partial pivoting, sequential): the
    /// factors stay for [`Stepper::solve_preconditioned`]. Cost (2/3)(3N)³ flops.
    fn factor(&mut self) {
        factor::lu_in_place(
            self.system.as_mut(),
            &mut self.perm,
            &mut self.perm_inv,
            Par::Seq,
            MemStack::new(&mut self.buffer),
            Default::default(),
        );
        self.factored = true;
    }

    /// Factorises the assembled system (LU with partial pivoting, sequential) and solves it.
    /// Cost: (2/3)(3N)³ flops for the factorisation, 2(3N)² for the solve.
    pub fn factor_and_solve(&mut self) -> StepSolution {
        let n = self.n;
        self.factor();
        let lu = self.system.as_ref();
        let perm = faer::perm::PermRef::new_checked(&self.perm, &self.perm_inv, 3 * n);
        let rhs: MatMut<'_, f64> = self.rhs.as_mut();
        solve::solve_in_place(lu, lu, perm, rhs, Par::Seq, MemStack::new(&mut self.buffer));
        let col = self.rhs.col_as_slice(0);
        StepSolution {
            position: col[..2 * n].to_vec(),
            tension: col[2 * n..].to_vec(),
        }
    }

    /// [`Stepper::assemble`] then [`Stepper::factor_and_solve`].
    pub fn solve(
        &mut self,
        star: &Geometry,
        hist: &[f64],
        vinf: &[f64],
        beta: f64,
    ) -> StepSolution {
        self.assemble(star, hist, vinf, beta);
        self.factor_and_solve()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::shape::ellipse_geometry;

    #[test]
    fn lu_solution_satisfies_the_assembled_system() {
        for lambda in [1.0, 7.0] {
            let n = 32;
            let g = ellipse_geometry(0.7, (0.5, 0.0), 0.3, n);
            let hist: Vec<f64> = g.x.iter().chain(&g.y).copied().collect();
            let vinf: Vec<f64> = g.y.iter().map(|y| 2.0 * y).chain(vec![0.0; n]).collect();
            let mut st = Stepper::new(n, lambda);
            assert_eq!(st.has_double_layer(), lambda != 1.0);
            st.assemble(&g, &hist, &vinf, 1e3);
            let (a, b) = (st.system.clone(), st.rhs.clone());
            let sol = st.factor_and_solve();
            let z: Vec<f64> = sol.position.iter().chain(&sol.tension).copied().collect();
            let res = (0..3 * n)
                .map(|i| ((0..3 * n).map(|j| a[(i, j)] * z[j]).sum::<f64>() - b[(i, 0)]).abs())
                .fold(0.0, f64::max);
            assert!(res < 1e-9, "λ = {lambda}: residual {res:e}");
        }
    }
}
