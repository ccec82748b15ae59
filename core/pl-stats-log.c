/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-stats"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-stats-log.h"
#include "pl-scene-io.h"

struct _PlStatsLog {
  guint          capacity;   /* 0: unlimited */
  PlStatsRecord *v;
  guint          n, cap;     /* records kept, allocated */
  guint          head;       /* ring: index of the oldest record once full */
};

double
pl_stats_culled_percent (const PlCullStats *stats, guint total)
{
  if (total == 0)
    return 0;
  double drawn = MIN ((double) stats->triangles_drawn, (double) total);
  return 100.0 * (1.0 - drawn / total);
}

PlStatsLog *
pl_stats_log_new (guint capacity)
{
  PlStatsLog *log = g_new0 (PlStatsLog, 1);
  log->capacity = capacity;
  return log;
}

void
pl_stats_log_free (PlStatsLog *log)
{
  if (log == NULL)
    return;
  g_free (log->v);
  g_free (log);
}

void
pl_stats_log_append (PlStatsLog *log, const PlStatsRecord *r)
{
  if (log->capacity > 0 && log->n == log->capacity)
    {
      /* Full ring: overwrite the oldest. */
      log->v[log->head] = *r;
      log->head = (log->head + 1) % log->capacity;
      return;
    }
  if (log->n == log->cap)
    {
      guint want = MAX (log->cap * 2, 64u);
      if (log->capacity > 0)
        want = MIN (want, log->capacity);
      log->v = g_renew (PlStatsRecord, log->v, want);
      log->cap = want;
    }
  log->v[log->n++] = *r;
}

void
pl_stats_log_clear (PlStatsLog *log)
{
  log->n = 0;
  log->head = 0;
}

guint pl_stats_log_length (const PlStatsLog *log) { return log->n; }
guint pl_stats_log_capacity (const PlStatsLog *log) { return log->capacity; }

const PlStatsRecord *
pl_stats_log_get (const PlStatsLog *log, guint i)
{
  g_return_val_if_fail (i < log->n, NULL);
  guint k = log->head + i;
  return &log->v[k < log->n ? k : k - log->n];
}

const PlStatsRecord *
pl_stats_log_last (const PlStatsLog *log)
{
  return log->n > 0 ? pl_stats_log_get (log, log->n - 1) : NULL;
}

#define STATS_COLUMNS(p) \
  p "cells_visited," p "portals_tested," p "objects_tested," p "objects_drawn," p "polygons_tested," \
  p "polygons_drawn," p "triangles_drawn," p "culled_pct," p "cull_us"

const char *
pl_stats_log_csv_header (void)
{
  return "frame,tour_frame,time_s,storey,eye_x,eye_y,eye_z,yaw_deg,method,interval_ms,cpu_us,total_triangles,"
         "dv_method," STATS_COLUMNS ("dv_") ",pvs_state," STATS_COLUMNS ("pvs_");
}

static void
add_double (GString *out, const char *fmt, double v)
{
  char buf[G_ASCII_DTOSTR_BUF_SIZE];
  g_string_append (out, g_ascii_formatd (buf, sizeof buf, fmt, isfinite (v) ? v : 0.0));
}

static void
add_stats (GString *out, const PlCullStats *s, guint total)
{
  g_string_append_printf (out, ",%u,%u,%u,%u,%u,%u,%u,", s->cells_visited, s->portals_tested, s->objects_tested,
                          s->objects_accepted, s->polygons_tested, s->polygons_accepted, s->triangles_drawn);
  add_double (out, "%.4f", pl_stats_culled_percent (s, total));
  g_string_append_c (out, ',');
  add_double (out, "%.3f", s->ns / 1e3);
}

static const char *
pvs_state_name (PlStatsPvsState s)
{
  switch (s)
    {
    case PL_STATS_PVS_CURRENT: return "current";
    case PL_STATS_PVS_STALE: return "stale";
    case PL_STATS_PVS_NONE: default: return "none";
    }
}

static void
add_record (GString *out, const PlStatsRecord *r)
{
  g_string_append_printf (out, "%u,%d,", r->frame, r->tour_frame);
  add_double (out, "%.6f", r->time_s);
  g_string_append_printf (out, ",%u,", r->storey);
  add_double (out, "%.4f", r->eye.x);
  g_string_append_c (out, ',');
  add_double (out, "%.4f", r->eye.y);
  g_string_append_c (out, ',');
  add_double (out, "%.4f", r->eye.z);
  g_string_append_c (out, ',');
  add_double (out, "%.3f", r->yaw * 180 / G_PI);
  const char *method = pl_cull_method_name (r->method);
  g_string_append_printf (out, ",%s,", method ? method : "");
  add_double (out, "%.3f", r->interval_ms);
  g_string_append_c (out, ',');
  add_double (out, "%.3f", r->cpu_ns / 1e3);
  const char *dv = pl_cull_method_name (r->dv_method);
  g_string_append_printf (out, ",%u,%s", r->total_triangles, dv ? dv : "");
  add_stats (out, &r->dv, r->total_triangles);
  g_string_append_printf (out, ",%s", pvs_state_name (r->pvs_state));
  add_stats (out, &r->pvs, r->total_triangles);
  g_string_append_c (out, '\n');
}

char *
pl_stats_log_to_csv (const PlStatsLog *log, gsize *len)
{
  GString *out = g_string_sized_new (256 + (gsize) log->n * 200);
  g_string_append (out, pl_stats_log_csv_header ());
  g_string_append_c (out, '\n');
  for (guint i = 0; i < log->n; i++)
    add_record (out, pl_stats_log_get (log, i));
  if (len)
    *len = out->len;
  return g_string_free (out, FALSE);
}

gboolean
pl_stats_log_save_csv (const PlStatsLog *log, const char *path, GError **error)
{
  gsize len;
  g_autofree char *csv = pl_stats_log_to_csv (log, &len);
  return pl_file_write_atomic (path, csv, len, error);
}
