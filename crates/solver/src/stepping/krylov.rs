//! GMRES with right preconditioning: the iterative solve of the implicit step's block system
//! ([`crate::stepping::stepper`]) when a factorisation of a nearby system is at hand.
//!
//! Saad & Schultz, SIAM J. Sci. Stat. Comput. 7 (1986) 856; right preconditioning as in Saad,
//! *Iterative Methods for Sparse Linear Systems* (2003), §9.3.2, in its flexible form (the
//! preconditioned vectors zⱼ = M⁻¹vⱼ are kept, so the solution x = Σ yⱼ zⱼ needs no further
//! application of M⁻¹). With right preconditioning the residual GMRES minimises is the true one,
//! ‖b − A x‖, so the stopping test `‖b − A x‖ ≤ tol ‖b‖` is a statement about the unpreconditioned
//! system.
//!
//! Arnoldi by modified Gram–Schmidt, the least-squares problem by Givens rotations; no restart:
//! the caller bounds the iterations and falls back to a direct solve when they do not suffice.
//! Everything is sequential and in a fixed order, so the result is bitwise reproducible.
//!
//! ```
//! use vesphase_solver::stepping::krylov::Gmres;
//! // A = [[4, 1], [2, 3]], b = [1, 2]: x = [0.1, 0.6]; M = diag(A) as the preconditioner.
//! let a = [[4.0, 1.0], [2.0, 3.0]];
//! let mut gmres = Gmres::new(2, 10);
//! let mut x = [0.0; 2];
//! let out = gmres.solve(
//!     &[1.0, 2.0],
//!     &mut x,
//!     1e-14,
//!     |v, w| for i in 0..2 { w[i] = a[i][0] * v[0] + a[i][1] * v[1] },
//!     |v| { v[0] /= 4.0; v[1] /= 3.0 },
//! );
//! assert!(out.converged && out.iterations <= 2);
//! assert!((x[0] - 0.1).abs() < 1e-14 && (x[1] - 0.6).abs() < 1e-14);
//! ```

/// What one [`Gmres::solve`] did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome {
    /// Arnoldi steps taken (applications of A and of M⁻¹).
    pub iterations: usize,
    /// ‖b − A x‖ / ‖b‖ at the end, from the Givens recurrence (exact in exact arithmetic).
    pub relative_residual: f64,
    /// Whether the tolerance was met within the iteration bound.
    pub converged: bool,
}

/// Workspace of GMRES for systems of one size: the Krylov basis, the preconditioned vectors and
/// the Hessenberg matrix. Memory: (2m + 1) n + O(m²) doubles for n unknowns and m iterations.
#[derive(Default)]
pub struct Gmres {
    n: usize,
    max_iterations: usize,
    /// Orthonormal Krylov basis v₀ … v_m (row j is vⱼ).
    basis: Vec<f64>,
    /// zⱼ = M⁻¹ vⱼ.
    preconditioned: Vec<f64>,
    /// Hessenberg matrix, column j holds h₀ⱼ … h_{j+1,j} (column-major, m + 1 rows).
    hessenberg: Vec<f64>,
    cos: Vec<f64>,
    sin: Vec<f64>,
    /// The right-hand side of the least-squares problem, ‖b‖ e₁ rotated.
    g: Vec<f64>,
}

impl Gmres {
    /// Workspace for `n` unknowns and at most `max_iterations` Arnoldi steps.
    pub fn new(n: usize, max_iterations: usize) -> Self {
        let m = max_iterations.max(1);
        Self {
            n,
            max_iterations: m,
            basis: vec![0.0; (m + 1) * n],
            preconditioned: vec![0.0; m * n],
            hessenberg: vec![0.0; (m + 1) * m],
            cos: vec![0.0; m],
            sin: vec![0.0; m],
            g: vec![0.0; m + 1],
        }
    }

    /// The iteration bound.
    pub fn max_iterations(&self) -> usize {
        self.max_iterations
    }

    /// Solves A x = b from the initial guess in `x` until ‖b − A x‖ ≤ `tol` ‖b‖ or the
    /// iteration bound, leaving the iterate in `x`. `apply(v, w)` sets w = A v;
    /// `precondition(v)` replaces v by M⁻¹ v. Cost: one A for the initial residual, and per
    /// iteration one A, one M⁻¹ and 4(j + 1) n flops of orthogonalisation at step j.
    pub fn solve(
        &mut self,
        b: &[f64],
        x: &mut [f64],
        tol: f64,
        mut apply: impl FnMut(&[f64], &mut [f64]),
        mut precondition: impl FnMut(&mut [f64]),
    ) -> Outcome {
        let n = self.n;
        assert!(b.len() == n && x.len() == n, "GMRES: sizes differ");
        let b_norm = norm(b);
        let beta = self.initial_residual(b, x, &mut apply);
        if beta <= tol * b_norm {
            return Outcome {
                iterations: 0,
                relative_residual: if b_norm > 0.0 { beta / b_norm } else { 0.0 },
                converged: true,
            };
        }
        for v in self.basis[..n].iter_mut() {
            *v /= beta;
        }
        self.g.fill(0.0);
        self.g[0] = beta;
        let mut residual = beta;
        let mut steps = 0;
        for j in 0..self.max_iterations {
            let hnext = self.arnoldi_step(j, &mut apply, &mut precondition);
            residual = self.givens_step(j);
            steps = j + 1;
            if residual <= tol * b_norm || hnext == 0.0 {
                break;
            }
        }
        self.add_correction(x, steps);
        Outcome {
            iterations: steps,
            relative_residual: residual / b_norm,
            converged: residual <= tol * b_norm,
        }
    }

    /// r₀ = b − A x₀ into v₀ (b itself from a zero guess, without applying A); returns
    /// β = ‖r₀‖.
    fn initial_residual(
        &mut self,
        b: &[f64],
        x: &[f64],
        apply: &mut impl FnMut(&[f64], &mut [f64]),
    ) -> f64 {
        let n = self.n;
        if x.iter().all(|v| *v == 0.0) {
            self.basis[..n].copy_from_slice(b);
        } else {
            apply(x, &mut self.basis[..n]);
            for (r, bi) in self.basis[..n].iter_mut().zip(b) {
                *r = bi - *r;
            }
        }
        norm(&self.basis[..n])
    }

    /// Arnoldi step j by modified Gram–Schmidt: z_j = M⁻¹ v_j, w = A z_j orthogonalised
    /// against v₀ … v_j into basis row j + 1 and normalised, its coefficients into column j of
    /// the Hessenberg matrix; returns h_{j+1,j} = ‖w‖ before normalising (0: the Krylov space
    /// is invariant).
    fn arnoldi_step(
        &mut self,
        j: usize,
        apply: &mut impl FnMut(&[f64], &mut [f64]),
        precondition: &mut impl FnMut(&mut [f64]),
    ) -> f64 {
        let (n, rows) = (self.n, self.max_iterations + 1);
        let (done, rest) = self.basis.split_at_mut((j + 1) * n);
        let z = &mut self.preconditioned[j * n..(j + 1) * n];
        z.copy_from_slice(&done[j * n..]);
        precondition(z);
        let w = &mut rest[..n];
        apply(z, w);
        let h = &mut self.hessenberg[j * rows..(j + 1) * rows];
        for i in 0..=j {
            let vi = &done[i * n..(i + 1) * n];
            let hij = dot(w, vi);
            h[i] = hij;
            for (wk, vk) in w.iter_mut().zip(vi) {
                *wk -= hij * vk;
            }
        }
        let hnext = norm(w);
        h[j + 1] = hnext;
        if hnext > 0.0 {
            for wk in w.iter_mut() {
                *wk /= hnext;
            }
        }
        hnext
    }

    /// Rotates Hessenberg column j by the earlier Givens rotations, then zeroes h_{j+1,j}
    /// with a new one, applied to g as well; returns |g_{j+1}|, the residual norm after
    /// step j.
    fn givens_step(&mut self, j: usize) -> f64 {
        let rows = self.max_iterations + 1;
        let h = &mut self.hessenberg[j * rows..(j + 1) * rows];
        for i in 0..j {
            let (c, s) = (self.cos[i], self.sin[i]);
            let (a, b) = (h[i], h[i + 1]);
            h[i] = c * a + s * b;
            h[i + 1] = -s * a + c * b;
        }
        let r = h[j].hypot(h[j + 1]);
        let (c, s) = if r == 0.0 {
            (1.0, 0.0)
        } else {
            (h[j] / r, h[j + 1] / r)
        };
        self.cos[j] = c;
        self.sin[j] = s;
        h[j] = r;
        h[j + 1] = 0.0;
        self.g[j + 1] = -s * self.g[j];
        self.g[j] *= c;
        self.g[j + 1].abs()
    }

    /// x += Σ y_j z_j, y from the triangular system R y = g of the first `steps` columns.
    fn add_correction(&self, x: &mut [f64], steps: usize) {
        let (n, rows) = (self.n, self.max_iterations + 1);
        let mut y = vec![0.0; steps];
        for i in (0..steps).rev() {
            let mut s = self.g[i];
            for k in i + 1..steps {
                s -= self.hessenberg[k * rows + i] * y[k];
            }
            y[i] = s / self.hessenberg[i * rows + i];
        }
        for (k, yk) in y.iter().enumerate() {
            let z = &self.preconditioned[k * n..(k + 1) * n];
            for (xi, zi) in x.iter_mut().zip(z) {
                *xi += yk * zi;
            }
        }
    }
}

/// a · b with four partial sums (a fixed order, so the result does not depend on anything but
/// the inputs; independent sums let the compiler vectorise).
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut s = [0.0; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = ca
        .remainder()
        .iter()
        .zip(cb.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in ca.zip(cb) {
        for k in 0..4 {
            s[k] += x[k] * y[k];
        }
    }
    (s[0] + s[1]) + (s[2] + s[3]) + tail
}

fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A nonsymmetric, diagonally dominant test matrix of size n.
    fn matrix(n: usize) -> Vec<Vec<f64>> {
        (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| {
                        let d = if i == j { 4.0 + i as f64 * 0.1 } else { 0.0 };
                        d + ((i * 7 + j * 3) % 11) as f64 / 11.0 - 0.4 + 0.2 * (j > i) as u8 as f64
                    })
                    .collect()
            })
            .collect()
    }

    fn max_diff(a: &[f64], b: &[f64]) -> f64 {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    }

    fn apply(a: &[Vec<f64>], v: &[f64], w: &mut [f64]) {
        for (wi, row) in w.iter_mut().zip(a) {
            *wi = row.iter().zip(v).map(|(x, y)| x * y).sum();
        }
    }

    #[test]
    fn unpreconditioned_gmres_solves_a_nonsymmetric_system_in_at_most_n_steps() {
        let n = 12;
        let a = matrix(n);
        let x_true: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).sin()).collect();
        let mut b = vec![0.0; n];
        apply(&a, &x_true, &mut b);
        let mut x = vec![0.0; n];
        let out = Gmres::new(n, n).solve(&b, &mut x, 1e-13, |v, w| apply(&a, v, w), |_| {});
        assert!(out.converged && out.iterations <= n, "{out:?}");
        let err = max_diff(&x, &x_true);
        assert!(err < 1e-12, "error {err:e}");
        // The recurrence's residual is the true one.
        let mut r = vec![0.0; n];
        apply(&a, &x, &mut r);
        let true_res = r
            .iter()
            .zip(&b)
            .map(|(a, b)| (a - b).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!((true_res / norm(&b) - out.relative_residual).abs() < 1e-13);
    }

    #[test]
    fn a_good_initial_guess_is_kept_and_refined() {
        let n = 12;
        let a = matrix(n);
        let x_true: Vec<f64> = (0..n).map(|i| 1.0 + (i as f64).cos()).collect();
        let mut b = vec![0.0; n];
        apply(&a, &x_true, &mut b);
        // Within 10⁻³ of the answer: GMRES corrects it; the exact answer needs no iteration.
        let mut x: Vec<f64> = x_true.iter().map(|v| v + 1e-3).collect();
        let mut applied = 0;
        let out = Gmres::new(n, n).solve(
            &b,
            &mut x,
            1e-13,
            |v, w| {
                applied += 1;
                apply(&a, v, w)
            },
            |_| {},
        );
        assert!(out.converged, "{out:?}");
        assert_eq!(
            applied,
            out.iterations + 1,
            "one application for the initial residual"
        );
        let err = max_diff(&x, &x_true);
        assert!(err < 1e-12, "error {err:e}");
        let mut exact = x_true.clone();
        let out = Gmres::new(n, n).solve(&b, &mut exact, 1e-13, |v, w| apply(&a, v, w), |_| {});
        assert_eq!(out.iterations, 0);
        assert_eq!(exact, x_true);
    }

    #[test]
    fn an_exact_preconditioner_converges_in_one_step_and_a_bound_is_reported() {
        let n = 6;
        // A diagonal: M⁻¹ = A⁻¹ exactly.
        let d: Vec<f64> = (0..n).map(|i| 1.0 + i as f64).collect();
        let b: Vec<f64> = (0..n).map(|i| 1.0 - 0.3 * i as f64).collect();
        let mut x = vec![0.0; n];
        let out = Gmres::new(n, 4).solve(
            &b,
            &mut x,
            1e-14,
            |v, w| {
                w.iter_mut()
                    .zip(v)
                    .zip(&d)
                    .for_each(|((w, v), d)| *w = d * v)
            },
            |v| v.iter_mut().zip(&d).for_each(|(v, d)| *v /= d),
        );
        assert_eq!(out.iterations, 1);
        for i in 0..n {
            assert!((x[i] - b[i] / d[i]).abs() < 1e-15);
        }
        // Two steps cannot solve a 12 × 12 system without help: converged is false.
        let a = matrix(12);
        let b = vec![1.0; 12];
        let mut x = vec![0.0; 12];
        let out = Gmres::new(12, 2).solve(&b, &mut x, 1e-13, |v, w| apply(&a, v, w), |_| {});
        assert!(!out.converged && out.iterations == 2 && out.relative_residual > 1e-6);
    }
}
