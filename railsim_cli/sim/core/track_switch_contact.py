"""Numba kernel: contact-table look-up on the switch panel, interpolated in s between cross-sections.

``stack[k]`` is the contact table (``railsim_cli.sim.contact.geometry.ContactTable.data``,
``[zone, i_roll, i_q, field]``) of the switch-panel cross-section k, all on the same ``grid``
(:meth:`railsim_cli.sim.track.Track.contact_table_series` builds them so); ``panel_s`` are the
sections' positions [m]. The sections are in the running-line frame, so one (q, roll) addresses
the same wheel position in every section.

At s between sections i and i+1 (weight w of i+1) each table is looked up at (q, roll) and the
fields are blended (1 − w)·T_i + w·T_{i+1}; the rail label is that of the nearer section. When
only one of the two has a point in the zone, it is used alone if its weight is at least 1/4
(the rule of :func:`railsim_cli.sim.core.contact_table.lookup` for grid corners), otherwise the
zone has no point there.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from railsim_cli.sim.core.contact_table import F_GAP, F_LABEL, F_VALID, N_FIELDS, N_ZONES, lookup
from railsim_cli.sim.core.track_lookup import section_at

OFF_PANEL = -2


@njit(cache=True)
def switch_panel_lookup(stack, grid, panel_s, zone, s, q, roll, out, tmp):
    """Blend the contact cells of the two sections around s into ``out[N_FIELDS]``.

    Returns 1 with a point, 0 when the zone has none, −1 when (q, roll) is outside the tables,
    ``OFF_PANEL`` (−2) when s is off the switch panel (use the plain rail's table).
    """
    i, w = section_at(panel_s, s)
    if i < 0:
        return OFF_PANEL
    st0 = lookup(stack[i], grid, zone, q, roll, out)
    st1 = lookup(stack[i + 1], grid, zone, q, roll, tmp)
    if st0 < 0 or st1 < 0:
        return -1
    if st0 == 1 and st1 == 1:
        label = out[F_LABEL] if w < 0.5 else tmp[F_LABEL]
        for k in range(N_FIELDS):
            out[k] = (1.0 - w) * out[k] + w * tmp[k]
        out[F_LABEL] = label
        return 1
    if st0 == 1:
        return 1 if 1.0 - w >= 0.25 else 0
    if st1 == 1 and w >= 0.25:
        for k in range(N_FIELDS):
            out[k] = tmp[k]
        return 1
    return 0


def stack_tables(tables) -> tuple[np.ndarray, np.ndarray]:
    """Stack ContactTables built on one grid into (``stack[k, zone, roll, q, field]``, ``grid``)."""
    grid = np.asarray(tables[0].grid, dtype=np.float64)
    for t in tables[1:]:
        if not np.allclose(t.grid, grid, rtol=0.0, atol=1e-12):
            raise ValueError("the contact tables of a switch-panel series must share one grid")
    return np.ascontiguousarray(np.stack([t.data for t in tables]), dtype=np.float64), grid


# ---------------------------------------------------------------------------------------------
# Run layout: the plain rail and the switch-panel sections in ONE table (for the vehicle kernel)
#
# ``tab[N_ZONES * b + zone, i_roll, i_q, field]``: block b = 0 is the plain rail, block k + 1 the
# switch-panel section k, all on one grid.  ``grid`` is extended:
# ``[q_min, q_step, n_q, roll_min, roll_step, n_roll, K, panel_side, panel_s[0] ... panel_s[K-1]]``
# (K sections, panel_side 0 = left rail, 1 = right rail).  A plain 6-entry grid means no panel.
# railsim_cli.sim.track.panel_tables.run_tables builds these arrays.
# ---------------------------------------------------------------------------------------------
G_N_SECTIONS = 6
G_PANEL_SIDE = 7
G_PANEL_S0 = 8


@njit(cache=True)
def panel_section(grid, side, s):
    """(i, w): the switch-panel sections i, i+1 around s and the weight of i+1 for the wheel on
    rail ``side`` (0 left, 1 right); (-1, 0) without a panel, on the other rail or off the panel."""
    if grid.shape[0] <= G_PANEL_S0:
        return -1, 0.0
    if int(grid[G_PANEL_SIDE]) != side:
        return -1, 0.0
    k = int(grid[G_N_SECTIONS])
    return section_at(grid[G_PANEL_S0:G_PANEL_S0 + k], s)


@njit(cache=True)
def panel_local_table(tab, grid, i, w, q, roll, loc, loc_grid):
    """The 2 x 2 grid cell around (q, roll), blended in s between sections i and i+1, as a table.

    Writes ``loc[zone, 2, 2, N_FIELDS]`` and ``loc_grid[6]`` so that the contact kernel
    (``contact_kernel.wheel_contact(loc, loc_grid, ...)``) evaluated at the returned q gives the
    bilinear (q, roll) interpolation of the blend ``(1 - w)·T_i + w·T_{i+1}``.  Corner by corner: a
    point present in both sections is blended; one present in one section only is kept with its
    validity scaled by that section's weight (the kernel weights corners by validity and drops a
    zone below 1/4 of the weight, so a point vanishing between sections fades out over the
    interval instead of jumping); the rail label is that of the nearer section's point.
    Returns the q to pass to the kernel (inside the local cell), or NaN outside the table.
    """
    nq = int(grid[2])
    nr = int(grid[5])
    fq = (q - grid[0]) / grid[1]
    fr = (roll - grid[3]) / grid[4]
    if not (fq >= 0.0 and fq <= nq - 1 and fr >= 0.0 and fr <= nr - 1):
        return np.nan
    iq = min(int(fq), nq - 2)
    ir = min(int(fr), nr - 2)
    tq = min(fq - iq, 1.0 - 1e-9)
    tr = min(fr - ir, 1.0 - 1e-9)
    b0 = N_ZONES * (i + 1)
    b1 = N_ZONES * (i + 2)
    for zone in range(N_ZONES):
        for a in range(2):
            for c in range(2):
                c0 = tab[b0 + zone, ir + a, iq + c]
                c1 = tab[b1 + zone, ir + a, iq + c]
                out = loc[zone, a, c]
                v0 = c0[F_VALID] > 0.5
                v1 = c1[F_VALID] > 0.5
                if v0 and v1:
                    for f in range(N_FIELDS):
                        out[f] = (1.0 - w) * c0[f] + w * c1[f]
                    out[F_LABEL] = c0[F_LABEL] if w < 0.5 else c1[F_LABEL]
                    out[F_VALID] = 1.0
                elif v0:
                    for f in range(N_FIELDS):
                        out[f] = c0[f]
                    out[F_VALID] = 1.0 - w
                elif v1:
                    for f in range(N_FIELDS):
                        out[f] = c1[f]
                    out[F_VALID] = w
                else:
                    for f in range(N_FIELDS):
                        out[f] = 0.0
                    out[F_GAP] = 1.0
    loc_grid[0] = q - tq * grid[1]
    loc_grid[1] = grid[1]
    loc_grid[2] = 2.0
    loc_grid[3] = roll - tr * grid[4]
    loc_grid[4] = grid[4]
    loc_grid[5] = 2.0
    return q


@njit(cache=True)
def panel_rigid_gap(tab, grid, i, w, q, roll, tmp):
    """Rigid-contact gap [m] at (q, roll) on the panel between sections i, i+1 (weight w of i+1):
    the smaller of the two zones' gaps, each blended in s (a zone present in one section only
    counts while its weight is at least 1/4); 1.0 where neither zone has a point."""
    best = 1.0
    for zone in range(N_ZONES):
        g = 0.0
        wt = 0.0
        for j in range(2):
            b = N_ZONES * (i + 1 + j) + zone
            if lookup(tab, grid, b, q, roll, tmp) == 1:
                wj = w if j == 1 else 1.0 - w
                g += wj * tmp[0]
                wt += wj
        if wt >= 0.25 and g / wt < best:
            best = g / wt
    return best
