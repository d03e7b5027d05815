// Second-order pair states (-sph_reconstruct muscl, docs/accuracy.md): the primitive states (rho, u, p)
// of each particle extrapolated to its two contacts with limited slopes in the mass coordinate, for
// the nearest-neighbour pairs of the consistent scheme.
// References: van Leer, J. Comput. Phys. 32 (1979) 101 (MUSCL); Toro (2009) §13.4 (limiters), §14.
#pragma once
#include "riemann/riemann.hpp"
#include "sph/sph.hpp"

namespace csph {

// Fills sph->dq_rho, dq_u, dq_p: the limited half increments dq_i = s_i m_i / 2 of each primitive
// variable, where s_i = limiter((q_i - q_{i-1}) / m_{i-1/2}, (q_{i+1} - q_i) / m_{i+1/2}) is the slope
// in the mass coordinate (m_{i+1/2} = (m_i + m_{i+1})/2, the mass distance between the two centres).
// The particle's state at its right contact is q_i + dq_i, at its left contact q_i - dq_i. The end
// particles of a non-periodic chain get dq = 0 (first order, on their boundary side and inside).
// Needs sph->p (SPHComputeDerived) and sph->quiet (SPHFindQuiescent: slopes on its `near` particles only).
// Recomputed from the state at every RHS: nothing is kept.
void SPHReconstruct(SPHContext *sph, const PetscScalar *u);

// The pair states of the nearest-neighbour pair (i, j = i's right neighbour): i's right-contact state
// and j's left-contact state, with c from the reconstructed rho and p. Falls back to the particles'
// own states (first order) for the whole pair when a reconstructed rho or p is not positive.
// Returns true when the reconstructed states were used.
bool SPHReconstructedPair(const SPHContext *sph, const PetscScalar *u, PetscInt i, PetscInt j, PairState *L, PairState *R);

} // namespace csph
