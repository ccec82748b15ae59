/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-stats-log.h: per-frame culling statistics, kept in order and written
 * as CSV.
 *
 * A record holds one rendered frame: where the viewer was, the method that
 * drew the frame with its frame interval and CPU time, and — for the same
 * view — the figures of dynamic visibility and of PVS + view frustum culling
 * side by side (PlCullStats each), so the two can be compared frame by
 * frame. A log keeps the last `capacity` records (a ring: the live plot's
 * few hundred frames) or every record (capacity 0: a whole tour).
 *
 * The CSV has one header line and one line per record, oldest first,
 * numbers in the C locale, no quoting (no field contains a comma). The
 * columns are those of pl_stats_log_csv_header(): the frame, the viewer and
 * the drawing method, then the same nine figures for "dv_" and for "pvs_"
 * (cells visited, portals tested, objects tested and drawn, polygons
 * tested and drawn, triangles drawn, percentage of triangles culled, cull
 * time in microseconds). */
#pragma once

#include "pl-types.h"
#include "pl-cull.h"

G_BEGIN_DECLS

typedef enum {
  PL_STATS_PVS_NONE,      /* no PVS: pvs+vfc fell back to view frustum culling */
  PL_STATS_PVS_CURRENT,   /* computed for the scene as it is */
  PL_STATS_PVS_STALE,     /* computed before the last edits */
} PlStatsPvsState;

typedef struct {
  guint           frame;          /* running number of the frame (set by the caller) */
  gint            tour_frame;     /* the tour frame shown, -1 when walking */
  double          time_s;         /* seconds since recording started */
  PlVec3          eye;
  double          yaw;            /* radians */
  guint           storey;
  PlCullMethod    method;         /* the method that drew the frame */
  double          interval_ms;    /* since the previous frame; 0 when unknown */
  guint64         cpu_ns;         /* cull plus draw submission on the CPU */
  guint           total_triangles;/* triangles of the whole model */
  PlCullMethod    dv_method;      /* PL_CULL_DV_OBJECT or PL_CULL_DV_POLYGON */
  PlCullStats     dv;
  PlCullStats     pvs;            /* pvs+vfc */
  PlStatsPvsState pvs_state;
} PlStatsRecord;

/* Percentage of the model's triangles that `stats` culled (0 for an empty model). */
double pl_stats_culled_percent (const PlCullStats *stats, guint total_triangles);

typedef struct _PlStatsLog PlStatsLog;

/* A log of at most `capacity` records (0: unlimited). */
PlStatsLog          *pl_stats_log_new        (guint capacity);
void                 pl_stats_log_free       (PlStatsLog *log);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (PlStatsLog, pl_stats_log_free)

/* Appends a copy; with the ring full the oldest record is dropped. */
void                 pl_stats_log_append     (PlStatsLog *log, const PlStatsRecord *record);
void                 pl_stats_log_clear      (PlStatsLog *log);
guint                pl_stats_log_length     (const PlStatsLog *log);
guint                pl_stats_log_capacity   (const PlStatsLog *log);
/* Record i, 0 the oldest kept (i < length); valid until the next append or clear. */
const PlStatsRecord *pl_stats_log_get        (const PlStatsLog *log, guint i);
/* The newest record, or NULL when empty. */
const PlStatsRecord *pl_stats_log_last       (const PlStatsLog *log);

/* The CSV header line, without a newline. Static string. */
const char          *pl_stats_log_csv_header (void);
/* The whole log as CSV (header and one line per record, each ending in
 * "\n"); NUL-terminated, owned by the caller; *len (may be NULL) gets the
 * length. */
char                *pl_stats_log_to_csv     (const PlStatsLog *log, gsize *len);
/* Writes the CSV to `path` atomically (pl_file_write_atomic()). */
gboolean             pl_stats_log_save_csv   (const PlStatsLog *log, const char *path, GError **error);

G_END_DECLS
