/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-types.h: basic value types shared by every core module. */
#pragma once

#include <glib.h>

G_BEGIN_DECLS

/* Plan coordinates are metres: x east, y north, z up. */
typedef struct { double x, y; } PlVec2;
typedef struct { double x, y, z; } PlVec3;

/* Axis-aligned boxes; an empty box has min > max (see pl_box2_empty()). */
typedef struct { PlVec2 min, max; } PlBox2;
typedef struct { PlVec3 min, max; } PlBox3;

/* A half-open range of triangles in a PlModel's index buffer. */
typedef struct { guint first; guint count; } PlRange;

typedef struct _PlScene    PlScene;
typedef struct _PlCatalog  PlCatalog;
typedef struct _PlModel    PlModel;
typedef struct _PlPath     PlPath;

static inline PlVec2 pl_vec2 (double x, double y) { PlVec2 v = { x, y }; return v; }
static inline PlVec3 pl_vec3 (double x, double y, double z) { PlVec3 v = { x, y, z }; return v; }
static inline PlVec2 pl_vec2_sub (PlVec2 a, PlVec2 b) { return pl_vec2 (a.x - b.x, a.y - b.y); }
static inline PlVec2 pl_vec2_add (PlVec2 a, PlVec2 b) { return pl_vec2 (a.x + b.x, a.y + b.y); }
static inline PlVec2 pl_vec2_scale (PlVec2 a, double s) { return pl_vec2 (a.x * s, a.y * s); }
static inline double pl_vec2_dot (PlVec2 a, PlVec2 b) { return a.x * b.x + a.y * b.y; }
/* z of the 3D cross product: > 0 when b is counter-clockwise of a. */
static inline double pl_vec2_cross (PlVec2 a, PlVec2 b) { return a.x * b.y - a.y * b.x; }
static inline PlVec2 pl_vec2_lerp (PlVec2 a, PlVec2 b, double t) { return pl_vec2 (a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t); }
static inline PlVec3 pl_vec3_sub (PlVec3 a, PlVec3 b) { return pl_vec3 (a.x - b.x, a.y - b.y, a.z - b.z); }
static inline PlVec3 pl_vec3_add (PlVec3 a, PlVec3 b) { return pl_vec3 (a.x + b.x, a.y + b.y, a.z + b.z); }
static inline PlVec3 pl_vec3_scale (PlVec3 a, double s) { return pl_vec3 (a.x * s, a.y * s, a.z * s); }
static inline double pl_vec3_dot (PlVec3 a, PlVec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline PlVec3 pl_vec3_cross (PlVec3 a, PlVec3 b)
{
  return pl_vec3 (a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

static inline PlBox2 pl_box2_empty (void)
{
  PlBox2 b = { { G_MAXDOUBLE, G_MAXDOUBLE }, { -G_MAXDOUBLE, -G_MAXDOUBLE } };
  return b;
}
static inline void pl_box2_add (PlBox2 *b, PlVec2 p)
{
  b->min.x = MIN (b->min.x, p.x); b->min.y = MIN (b->min.y, p.y);
  b->max.x = MAX (b->max.x, p.x); b->max.y = MAX (b->max.y, p.y);
}
static inline gboolean pl_box2_overlaps (const PlBox2 *a, const PlBox2 *b)
{
  return a->min.x <= b->max.x && b->min.x <= a->max.x && a->min.y <= b->max.y && b->min.y <= a->max.y;
}
static inline PlBox3 pl_box3_empty (void)
{
  PlBox3 b = { { G_MAXDOUBLE, G_MAXDOUBLE, G_MAXDOUBLE }, { -G_MAXDOUBLE, -G_MAXDOUBLE, -G_MAXDOUBLE } };
  return b;
}
static inline void pl_box3_add (PlBox3 *b, PlVec3 p)
{
  b->min.x = MIN (b->min.x, p.x); b->min.y = MIN (b->min.y, p.y); b->min.z = MIN (b->min.z, p.z);
  b->max.x = MAX (b->max.x, p.x); b->max.y = MAX (b->max.y, p.y); b->max.z = MAX (b->max.z, p.z);
}

G_END_DECLS
