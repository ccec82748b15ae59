/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-stats-panel.h: per-frame culling statistics, dynamic visibility and
 * PVS + view frustum culling side by side.
 *
 * For every frame the 3D view renders, the panel runs whichever of the two
 * methods did not draw it on the same view, so both columns always describe
 * the current frame: cells visited, portals tested, objects tested and
 * drawn, triangles drawn, the share of the model culled, the cull time; the
 * frame's CPU time and rate; the PVS's memory, precompute time and whether
 * it is stale (with the edits since, a Recompute button and its progress).
 * A live plot shows the last few hundred frames: triangles per method and
 * CPU time per frame. While the tour plays every frame is recorded;
 * win.export-stats (Ctrl+E) saves the recording as CSV (pl-stats-log.h). */
#pragma once

#include <gtk/gtk.h>

#include "pl-document.h"
#include "pl-gl-view.h"
#include "pl-window.h"
#include "pl-stats-log.h"

G_BEGIN_DECLS

#define PL_TYPE_STATS_PANEL (pl_stats_panel_get_type ())
G_DECLARE_FINAL_TYPE (PlStatsPanel, pl_stats_panel, PL, STATS_PANEL, GtkWidget)

/* Frames kept for the live plot. */
#define PL_STATS_PLOT_FRAMES 300

GtkWidget        *pl_stats_panel_new           (void);
void              pl_stats_panel_set_document  (PlStatsPanel *panel, PlDocument *doc);
void              pl_stats_panel_set_gl_view   (PlStatsPanel *panel, PlGlView *gl_view);

/* The last PL_STATS_PLOT_FRAMES frames, and the frames of the tour played
 * last (or playing now). Borrowed. */
const PlStatsLog *pl_stats_panel_get_history   (PlStatsPanel *panel);
const PlStatsLog *pl_stats_panel_get_recording (PlStatsPanel *panel);

/* Writes the recording as CSV to `file` (a local file). */
gboolean          pl_stats_panel_export        (PlStatsPanel *panel, GFile *file, GError **error);

/* Makes a panel for `window`, puts it in the "stats_slot", and adds the
 * window action win.export-stats (a file chooser, then the CSV). */
PlStatsPanel     *pl_stats_panel_attach        (PlWindow *window);

G_END_DECLS
