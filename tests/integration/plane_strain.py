"""A reference for the bonded mould: plane-strain finite elements (bilinear quadrilaterals,
2 x 2 Gauss points) of an elastic layer on a rigid base, loaded as fix sph/shrink's paper
rule loads it, by the initial stress E eps_s on the diagonal.  The layer is free on its top
and ends and fixed on the base plane; half of it is solved, with u_x = 0 on the mid-plane.
"""

import numpy as np
import scipy.sparse as sparse
import scipy.sparse.linalg as sparse_linalg


class BondedLayer:
    """u on the nodes of a grid of spacing ~element over [0, length / 2] x [0, h]."""

    def __init__(self, length, h, element, E, nu, shrinkage):
        self.length = length
        nx, ny = round(length / 2 / element), round(h / element)
        self.ex, self.ey = length / 2 / nx, h / ny
        lam = E * nu / ((1 + nu) * (1 - 2 * nu))
        mu = E / (2 * (1 + nu))
        self.lam, self.mu, self.initial = lam, mu, E * shrinkage
        D = np.array([[lam + 2 * mu, lam, 0.0], [lam, lam + 2 * mu, 0.0], [0.0, 0.0, mu]])

        # the element's stiffness and the load of the initial stress, -int B^T sigma_0
        stiffness, load = np.zeros((8, 8)), np.zeros(8)
        corner_xi, corner_eta = np.array([-1, 1, 1, -1]), np.array([-1, -1, 1, 1])
        gauss = 1.0 / np.sqrt(3.0)
        for xi in (-gauss, gauss):
            for eta in (-gauss, gauss):
                dndx = 0.25 * corner_xi * (1 + eta * corner_eta) * 2 / self.ex
                dndy = 0.25 * corner_eta * (1 + xi * corner_xi) * 2 / self.ey
                B = np.zeros((3, 8))
                B[0, 0::2], B[1, 1::2] = dndx, dndy
                B[2, 0::2], B[2, 1::2] = dndy, dndx
                weight = self.ex * self.ey / 4
                stiffness += B.T @ D @ B * weight
                load -= B.T @ np.array([self.initial, self.initial, 0.0]) * weight

        def node(i, j):
            return j * (nx + 1) + i

        i, j = np.meshgrid(np.arange(nx), np.arange(ny))
        i, j = i.ravel(), j.ravel()
        corners = np.stack([node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)], 1)
        dofs = np.empty((len(corners), 8), dtype=np.int64)
        dofs[:, 0::2], dofs[:, 1::2] = 2 * corners, 2 * corners + 1
        ndof = 2 * (nx + 1) * (ny + 1)
        K = sparse.coo_matrix((np.tile(stiffness.ravel(), len(corners)),
                               (np.repeat(dofs, 8, 1).ravel(), np.tile(dofs, (1, 8)).ravel())),
                              shape=(ndof, ndof)).tocsr()
        F = np.zeros(ndof)
        np.add.at(F, dofs.ravel(), np.tile(load, len(corners)))

        held = np.zeros(ndof, dtype=bool)
        base = node(np.arange(nx + 1), 0)
        held[2 * base] = held[2 * base + 1] = True
        held[2 * node(nx, np.arange(ny + 1))] = True    # the mid-plane
        free = ~held
        u = np.zeros(ndof)
        u[free] = sparse_linalg.spsolve(K[free][:, free].tocsc(), F[free])
        self.ux = u[0::2].reshape(ny + 1, nx + 1)
        self.uy = u[1::2].reshape(ny + 1, nx + 1)

    def displacement(self, x, y):
        """(u_x, u_y) at points of the whole layer, bilinear in the element that holds each;
        the right half is the left one mirrored (u_x odd about the mid-plane, u_y even)."""
        right = x > self.length / 2
        xm = np.where(right, self.length - x, x)
        i = np.clip((xm / self.ex).astype(int), 0, self.ux.shape[1] - 2)
        j = np.clip((y / self.ey).astype(int), 0, self.ux.shape[0] - 2)
        s, t = xm / self.ex - i, y / self.ey - j

        def bilinear(f):
            return (f[j, i] * (1 - s) * (1 - t) + f[j, i + 1] * s * (1 - t)
                    + f[j + 1, i] * (1 - s) * t + f[j + 1, i + 1] * s * t)

        return np.where(right, -1.0, 1.0) * bilinear(self.ux), bilinear(self.uy)

    def far_field_settlement(self, y):
        """The vertical displacement at height y far from the ends, where the layer is
        laterally restrained: (lambda + 2 mu) eps_yy + sigma_0 = 0 through the thickness."""
        return -self.initial * y / (self.lam + 2 * self.mu)
