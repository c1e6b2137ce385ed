//! One vesicle's system as a block of a coupled many-vesicle system
//! ([`crate::suspension`]): the assembled matrix A_ii and right-hand side, its LU as the
//! block of a block-diagonal preconditioner, and the operators the other vesicles' equations
//! need of it (S at the nodes, B = ∂_s⁴, T σ = (σ X_s)_s). New methods only: the one-vesicle
//! step does not go through here.

use super::Stepper;
use faer::dyn_stack::MemStack;
use faer::linalg::lu::partial_pivoting::solve;
use faer::{Mat, MatRef, Par};

impl Stepper {
    /// A copy of the assembled 3N × 3N system and of its right-hand side (after
    /// [`Stepper::assemble`], before any factorisation). Cost 9N² copies.
    pub fn assembled(&self) -> (Mat<f64>, Vec<f64>) {
        assert!(!self.factored, "the system was factorised already");
        (self.system.clone(), self.rhs.col_as_slice(0).to_vec())
    }

    /// Factorises the assembled system in place, for [`Stepper::block_solve`]. Cost
    /// (2/3)(3N)³ flops.
    pub fn factor_block(&mut self) {
        self.factor();
    }

    /// Solves A_ii x = `v` in place with the factors of [`Stepper::factor_block`]. Cost
    /// 2(3N)² flops.
    pub fn block_solve(&mut self, v: &mut [f64]) {
        assert!(self.factored, "factor_block first");
        let m = 3 * self.n;
        let lu = self.system.as_ref();
        let perm = faer::perm::PermRef::new_checked(&self.perm, &self.perm_inv, m);
        let rhs = faer::MatMut::from_column_major_slice_mut(v, m, 1);
        solve::solve_in_place(lu, lu, perm, rhs, Par::Seq, MemStack::new(&mut self.buffer));
    }

    /// The self single layer S_ii at the nodes of X* (2N × 2N, Kress's rule), as assembled.
    pub fn single_layer(&self) -> MatRef<'_, f64> {
        self.layers.as_ref().submatrix(0, 0, 2 * self.n, 2 * self.n)
    }

    /// B = ∂_s⁴ at X* (N × N), as assembled.
    pub fn bending(&self) -> MatRef<'_, f64> {
        self.bending.as_ref()
    }

    /// T = [D_s diag(t_x); D_s diag(t_y)] at X* (2N × N): T σ = (σ X_s)_s.
    pub fn tension_operator(&self) -> MatRef<'_, f64> {
        self.tension.as_ref()
    }

    /// The viscosity contrast λ.
    pub fn viscosity_ratio(&self) -> f64 {
        self.lambda
    }
}
