/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-stats-panel-private.h: the statistics panel's struct, shared by
 * pl-stats-panel.c (data, labels, export) and pl-stats-panel-build.c
 * (widgets and the live plot). */
#pragma once

#include "pl-stats-panel.h"
#include "pl-chart.h"

G_BEGIN_DECLS

/* Labels change at most this often (ms), so numbers stay readable while
 * the tour plays; the last frame is always shown once things settle. The
 * plot scrolls at 10 Hz. Both are far below the frame rate on purpose: a
 * changed label is laid out again and the plot is painted and uploaded
 * again, and GTK redraws the whole window on every frame, so their cost
 * counts on every frame they change. */
#define LABEL_INTERVAL_MS 200
#define PLOT_INTERVAL_MS  100
/* Frames further apart than this are not a frame rate. */
#define CONTINUOUS_MS 250.0

typedef enum {
  ROW_CELLS,
  ROW_PORTALS,
  ROW_OBJECTS_TESTED,
  ROW_OBJECTS_DRAWN,
  ROW_TRIANGLES,
  ROW_CULLED,
  ROW_CULL_TIME,
  N_ROWS
} Row;

enum { COL_DV, COL_PVS, N_COLS };

struct _PlStatsPanel {
  GtkWidget     parent_instance;

  PlDocument   *doc;
  PlGlView     *gl_view;
  PlStatsLog   *history;        /* the plot's frames */
  PlStatsLog   *recording;      /* the tour being (or last) played */
  gboolean      recording_on;
  gint64        recording_start_us;
  gint64        history_start_us;
  guint         frame_counter;
  PlCullMethod  dv_method;      /* the DV level compared: the last DV method drawn */
  PlVisibleSet  scratch;
  double        fps;            /* smoothed over continuous frames, 0 when not continuous */

  gint64        last_labels_us;
  guint         labels_source;
  gint64        last_plot_us;
  guint         plot_source;

  GtkWidget    *header[N_COLS];
  GtkWidget    *value[N_ROWS][N_COLS];
  GtkWidget    *cpu_value, *rate_value;
  GtkWidget    *plot;
  PlChart      *tri_chart, *cpu_chart;
  GtkWidget    *pvs_state, *pvs_detail;
  GtkWidget    *pvs_progress, *pvs_button, *pvs_cancel;
  GtkWidget    *recording_label;
  GtkWidget    *export_button;
  GtkFileChooserNative *chooser;
  GtkWindow    *window;          /* for win.export-stats; weak */
};

static inline gboolean
_pl_stats_is_dv (PlCullMethod m)
{
  return m == PL_CULL_DV_OBJECT || m == PL_CULL_DV_POLYGON;
}

/* Builds the panel's widgets (pl-stats-panel-build.c). */
void _pl_stats_panel_build (PlStatsPanel *self);

G_END_DECLS
