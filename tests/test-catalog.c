/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The furniture catalog: names, lookups, mesh hygiene of every type,
 * footprints and top surfaces, realistic sizes, the staircase, determinism. */
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-catalog.h"
#include "mesh-check.h"

/* Every name here is stored in scene files: none may disappear or change. */
static const char *const stable_names[] = {
  "desk", "office-chair", "chair", "table", "bookshelf", "filing-cabinet", "sofa", "bed",
  "computer", "plant", "floor-lamp", "whiteboard", "lab-bench", "locker", "cabinet",
  "coat-rack", "bin", "printer", "staircase", "armchair", "coffee-table", "desk-lamp",
};

static gboolean
name_is_well_formed (const char *s)
{
  /* Lower-case words joined by single hyphens. */
  if (!g_ascii_islower (s[0]))
    return FALSE;
  for (const char *p = s; *p; p++)
    if (!(g_ascii_islower (*p) || (*p == '-' && g_ascii_islower (p[1]) && p > s && p[-1] != '-')))
      return FALSE;
  return TRUE;
}

static void
test_names (void)
{
  g_autoptr (PlCatalog) c = pl_catalog_new ();
  guint n = pl_catalog_n_types (c);
  g_assert_cmpuint (n, >=, 14);
  for (guint i = 0; i < n; i++)
    {
      const PlFurnitureType *t = pl_catalog_get (c, i);
      g_assert_true (name_is_well_formed (t->name));
      g_assert_nonnull (t->label);
      g_assert_true (g_ascii_isupper (t->label[0]));
      for (guint j = 0; j < i; j++)
        {
          g_assert_cmpstr (pl_catalog_get (c, j)->name, !=, t->name);
          g_assert_cmpstr (pl_catalog_get (c, j)->label, !=, t->label);
        }
    }
  for (guint i = 0; i < G_N_ELEMENTS (stable_names); i++)
    if (!pl_catalog_lookup (c, stable_names[i], NULL))
      g_error ("catalog lost the type \"%s\"", stable_names[i]);
  /* The checker itself must reject bad names. */
  const char *bad[] = { "Desk", "office_chair", "-desk", "desk-", "floor--lamp", "chair2", "", "lab bench" };
  for (guint i = 0; i < G_N_ELEMENTS (bad); i++)
    g_assert_false (name_is_well_formed (bad[i]));
}

static void
test_lookup (void)
{
  g_autoptr (PlCatalog) c = pl_catalog_new ();
  for (guint i = 0; i < pl_catalog_n_types (c); i++)
    {
      guint k = G_MAXUINT;
      g_assert_true (pl_catalog_lookup (c, pl_catalog_get (c, i)->name, &k));
      g_assert_cmpuint (k, ==, i);
    }
  const char *unknown[] = { "Desk", "desk ", " desk", "", "sofa-bed", "deskx", "des" };
  for (guint i = 0; i < G_N_ELEMENTS (unknown); i++)
    {
      guint k = 1234;
      g_assert_false (pl_catalog_lookup (c, unknown[i], &k));
      g_assert_cmpuint (k, ==, 1234);   /* untouched on failure */
    }
  guint desk;
  g_assert_true (pl_catalog_lookup (c, "desk", &desk));
  g_assert_cmpstr (pl_catalog_get (c, desk)->label, ==, "Desk");
}

static void
test_refcount (void)
{
  PlCatalog *c = pl_catalog_new ();
  PlCatalog *d = pl_catalog_ref (c);
  g_assert_true (c == d);
  pl_catalog_unref (c);
  /* Still alive through the second reference. */
  g_assert_cmpuint (pl_catalog_n_types (d), >=, 14);
  g_assert_cmpuint (pl_mesh_n_triangles (&pl_catalog_get (d, 0)->mesh), >, 0);
  pl_catalog_unref (d);
  pl_catalog_unref (NULL);
}

static void
test_hygiene (void)
{
  g_autoptr (PlCatalog) c = pl_catalog_new ();
  guint total = 0;
  for (guint i = 0; i < pl_catalog_n_types (c); i++)
    {
      const PlFurnitureType *t = pl_catalog_get (c, i);
      guint n = pl_mesh_n_triangles (&t->mesh);
      g_test_message ("%-15s %4u triangles  %.3f x %.3f x %.3f m  top %.3f m (%.3f x %.3f)", t->name, n,
                      2 * t->half_extent.x, 2 * t->half_extent.y, t->height, t->top_height,
                      2 * t->top_half_extent.x, 2 * t->top_half_extent.y);
      if (n < 150 || n > 800)
        g_error ("%s: %u triangles, outside 150..800", t->name, n);
      total += n;
      mc_check_hygiene (&t->mesh, t->name);
      mc_check_closed (&t->mesh, t->name, NULL);
      /* Even a leaf or a handle's stand-off encloses some volume. */
      mc_check_outward (&t->mesh, t->name, 1e-9, NULL);
      /* Plausible materials: several colours, all opaque. */
      guint distinct = 1;
      for (guint v = 0; v < t->mesh.vertices.n; v++)
        {
          g_assert_cmpuint (t->mesh.vertices.v[v].color[3], ==, 255);
          if (memcmp (t->mesh.vertices.v[v].color, t->mesh.vertices.v[0].color, 3) != 0)
            distinct = 2;
        }
      /* The bin alone is one moulded piece of plastic. */
      if (distinct < 2 && strcmp (t->name, "bin") != 0)
        g_error ("%s: a single colour for every part", t->name);
    }
  g_test_message ("all types: %u triangles", total);
}

static void
test_extents (void)
{
  g_autoptr (PlCatalog) c = pl_catalog_new ();
  for (guint i = 0; i < pl_catalog_n_types (c); i++)
    {
      const PlFurnitureType *t = pl_catalog_get (c, i);
      const double eps = 1e-6;
      for (guint v = 0; v < t->mesh.vertices.n; v++)
        {
          const float *p = t->mesh.vertices.v[v].position;
          if (fabs (p[0]) > t->half_extent.x + eps || fabs (p[1]) > t->half_extent.y + eps ||
              p[2] < -eps || p[2] > t->height + eps)
            g_error ("%s: vertex %u (%g, %g, %g) outside ±%g × ±%g × [0, %g]", t->name, v, p[0], p[1], p[2],
                     t->half_extent.x, t->half_extent.y, t->height);
        }
      /* Tight and centred: the mesh reaches every side of the footprint and
       * both the floor and the stated height. */
      PlBox3 b = pl_mesh_bounds (&t->mesh);
      g_assert_cmpfloat (fabs (b.min.x + t->half_extent.x), <, 1e-5);
      g_assert_cmpfloat (fabs (b.max.x - t->half_extent.x), <, 1e-5);
      g_assert_cmpfloat (fabs (b.min.y + t->half_extent.y), <, 1e-5);
      g_assert_cmpfloat (fabs (b.max.y - t->half_extent.y), <, 1e-5);
      g_assert_cmpfloat (fabs (b.min.z), <, 1e-6);
      g_assert_cmpfloat (fabs (b.max.z - t->height), <, 1e-6);
    }
}

/* Is (x, y) under an upward flat face lying at height z? */
static gboolean
covered_at (const PlMesh *m, double x, double y, double z)
{
  for (guint t = 0; t < pl_mesh_n_triangles (m); t++)
    {
      const guint32 *ix = &m->indices.v[3 * t];
      PlVec3 a = mc_pos (m, ix[0]), b = mc_pos (m, ix[1]), c = mc_pos (m, ix[2]);
      PlVec3 f = mc_face_cross (m, t);
      if (!(f.z > 0.999 * sqrt (pl_vec3_dot (f, f))) || fabs (a.z - z) > 1e-4 || fabs (b.z - z) > 1e-4 ||
          fabs (c.z - z) > 1e-4)
        continue;
      PlVec2 q = pl_vec2 (x, y);
      PlVec2 a2 = pl_vec2 (a.x, a.y), b2 = pl_vec2 (b.x, b.y), c2 = pl_vec2 (c.x, c.y);
      if (pl_vec2_cross (pl_vec2_sub (b2, a2), pl_vec2_sub (q, a2)) >= 0 &&
          pl_vec2_cross (pl_vec2_sub (c2, b2), pl_vec2_sub (q, b2)) >= 0 &&
          pl_vec2_cross (pl_vec2_sub (a2, c2), pl_vec2_sub (q, c2)) >= 0)
        return TRUE;
    }
  return FALSE;
}

static void
test_top_surfaces (void)
{
  g_autoptr (PlCatalog) c = pl_catalog_new ();
  guint with_top = 0;
  for (guint i = 0; i < pl_catalog_n_types (c); i++)
    {
      const PlFurnitureType *t = pl_catalog_get (c, i);
      if (t->top_height == 0)
        {
          g_assert_cmpfloat (t->top_half_extent.x, ==, 0);
          g_assert_cmpfloat (t->top_half_extent.y, ==, 0);
          continue;
        }
      with_top++;
      g_assert_cmpfloat (t->top_height, >, 0);
      g_assert_cmpfloat (t->top_height, <=, t->height + 1e-6);
      g_assert_cmpfloat (t->top_half_extent.x, >, 0.1);
      g_assert_cmpfloat (t->top_half_extent.y, >, 0.1);
      g_assert_cmpfloat (t->top_half_extent.x, <=, t->half_extent.x + 1e-6);
      g_assert_cmpfloat (t->top_half_extent.y, <=, t->half_extent.y + 1e-6);
      /* The surface is really there: a 9 × 9 grid over it (1 cm in from the
       * edges, which may be bevelled) lands on upward faces at top_height. */
      double hx = t->top_half_extent.x - 0.01, hy = t->top_half_extent.y - 0.01;
      for (int a = 0; a < 9; a++)
        for (int b = 0; b < 9; b++)
          {
            double x = -hx + 2 * hx * a / 8, y = -hy + 2 * hy * b / 8;
            if (!covered_at (&t->mesh, x, y, t->top_height))
              g_error ("%s: no top surface at (%g, %g, %g)", t->name, x, y, t->top_height);
          }
      /* And nothing stands on it: no vertex above it within its rectangle. */
      for (guint v = 0; v < t->mesh.vertices.n; v++)
        {
          const float *p = t->mesh.vertices.v[v].position;
          if (p[2] > t->top_height + 1e-4 && fabs (p[0]) < t->top_half_extent.x - 1e-3 &&
              fabs (p[1]) < t->top_half_extent.y - 1e-3)
            g_error ("%s: vertex (%g, %g, %g) above the top surface", t->name, p[0], p[1], p[2]);
        }
    }
  g_assert_cmpuint (with_top, >=, 6);
}

typedef struct {
  const char *name;
  double w0, w1, d0, d1, h0, h1;   /* width (x), depth (y), height ranges, metres */
  double t0, t1;                   /* top height range; 0, 0 = nothing rests on it */
} SizeCase;

static void
test_sizes (void)
{
  /* Ranges from common product sizes: a unit error (cm for m) or a swapped
   * axis would fall outside them. */
  const SizeCase cases[] = {
    { "desk", 1.2, 2.0, 0.6, 1.0, 0.70, 0.80, 0.70, 0.78 },
    { "office-chair", 0.5, 0.75, 0.5, 0.75, 0.9, 1.3, 0, 0 },
    { "chair", 0.4, 0.6, 0.4, 0.6, 0.75, 1.0, 0, 0 },
    { "table", 1.4, 3.0, 0.8, 1.4, 0.70, 0.78, 0.70, 0.78 },
    { "bookshelf", 0.6, 1.2, 0.25, 0.45, 1.5, 2.3, 1.5, 2.3 },
    { "filing-cabinet", 0.4, 0.55, 0.5, 0.75, 0.6, 1.5, 0.6, 1.5 },
    { "sofa", 1.4, 2.4, 0.75, 1.0, 0.7, 1.0, 0, 0 },
    { "bed", 0.9, 1.8, 1.9, 2.3, 0.4, 1.2, 0, 0 },
    { "computer", 0.5, 1.0, 0.3, 0.7, 0.35, 0.6, 0, 0 },
    { "plant", 0.3, 1.0, 0.3, 1.0, 0.6, 2.0, 0, 0 },
    { "floor-lamp", 0.25, 0.6, 0.25, 0.6, 1.4, 2.0, 0, 0 },
    { "whiteboard", 1.2, 2.4, 0.4, 0.8, 1.6, 2.2, 0, 0 },
    { "lab-bench", 1.2, 3.6, 0.6, 0.9, 0.85, 1.2, 0.85, 0.95 },
    { "locker", 0.3, 1.2, 0.4, 0.6, 1.7, 2.0, 1.7, 2.0 },
    { "cabinet", 0.6, 1.6, 0.35, 0.6, 0.7, 1.1, 0.7, 1.1 },
    { "coat-rack", 0.3, 0.6, 0.3, 0.6, 1.6, 2.0, 0, 0 },
    { "bin", 0.2, 0.45, 0.2, 0.45, 0.25, 0.5, 0, 0 },
    { "printer", 0.3, 0.6, 0.3, 0.6, 0.2, 0.5, 0, 0 },
    { "armchair", 0.65, 1.0, 0.7, 1.0, 0.7, 1.0, 0, 0 },
    { "coffee-table", 0.6, 1.4, 0.4, 0.9, 0.35, 0.55, 0.35, 0.55 },
    { "desk-lamp", 0.1, 0.4, 0.1, 0.45, 0.3, 0.7, 0, 0 },
  };
  g_autoptr (PlCatalog) c = pl_catalog_new ();
  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    {
      const SizeCase *k = &cases[i];
      guint type;
      g_assert_true (pl_catalog_lookup (c, k->name, &type));
      const PlFurnitureType *t = pl_catalog_get (c, type);
      double w = 2 * t->half_extent.x, d = 2 * t->half_extent.y;
      if (w < k->w0 || w > k->w1 || d < k->d0 || d > k->d1 || t->height < k->h0 || t->height > k->h1)
        g_error ("%s: %.3f × %.3f × %.3f m is not a plausible size", k->name, w, d, t->height);
      if (t->top_height < k->t0 || t->top_height > k->t1)
        g_error ("%s: top at %.3f m, expected %g..%g", k->name, t->top_height, k->t0, k->t1);
    }
}

/* The staircase: one storey (3.5 m) over a 4.5 m run, 1.2 m wide, twenty
 * equal steps rising toward −y, no top surface. */
static void
test_staircase (void)
{
  g_autoptr (PlCatalog) c = pl_catalog_new ();
  guint type;
  g_assert_true (pl_catalog_lookup (c, "staircase", &type));
  const PlFurnitureType *t = pl_catalog_get (c, type);
  g_assert_cmpfloat_with_epsilon (t->height, 3.5, 1e-6);
  g_assert_cmpfloat_with_epsilon (t->half_extent.x, 0.6, 1e-6);
  g_assert_cmpfloat_with_epsilon (t->half_extent.y, 2.25, 1e-6);
  g_assert_cmpfloat (t->top_height, ==, 0);
  /* Treads: upward flat faces between the stringers, grouped by height. */
  enum { MAX_LEVELS = 64 };
  double level_z[MAX_LEVELS], ymin[MAX_LEVELS], ymax[MAX_LEVELS];
  guint levels = 0;
  const PlMesh *m = &t->mesh;
  for (guint f = 0; f < pl_mesh_n_triangles (m); f++)
    {
      PlVec3 cr = mc_face_cross (m, f);
      const guint32 *ix = &m->indices.v[3 * f];
      PlVec3 a = mc_pos (m, ix[0]), b = mc_pos (m, ix[1]), q = mc_pos (m, ix[2]);
      if (!(cr.z > 0.999 * sqrt (pl_vec3_dot (cr, cr))) || a.z < 0.01 || fabs (a.x + b.x + q.x) / 3 > 0.5)
        continue;
      guint l;
      for (l = 0; l < levels && fabs (level_z[l] - a.z) > 1e-4; l++)
        ;
      if (l == levels)
        {
          g_assert_cmpuint (levels, <, MAX_LEVELS);
          level_z[l] = a.z, ymin[l] = G_MAXDOUBLE, ymax[l] = -G_MAXDOUBLE;
          levels++;
        }
      ymin[l] = MIN (ymin[l], MIN (a.y, MIN (b.y, q.y)));
      ymax[l] = MAX (ymax[l], MAX (a.y, MAX (b.y, q.y)));
    }
  g_assert_cmpuint (levels, ==, 20);
  /* Sort by height, then check equal rises, equal goings, rising toward −y. */
  for (guint i = 0; i < levels; i++)
    for (guint j = i + 1; j < levels; j++)
      if (level_z[j] < level_z[i])
        {
          double tz = level_z[i], t0 = ymin[i], t1 = ymax[i];
          level_z[i] = level_z[j], ymin[i] = ymin[j], ymax[i] = ymax[j];
          level_z[j] = tz, ymin[j] = t0, ymax[j] = t1;
        }
  for (guint i = 0; i < levels; i++)
    {
      g_assert_cmpfloat_with_epsilon (level_z[i], 0.175 * (i + 1), 1e-5);
      g_assert_cmpfloat_with_epsilon (ymax[i] - ymin[i], 0.225, 1e-5);
      if (i > 0)
        g_assert_cmpfloat_with_epsilon (ymax[i], ymin[i - 1], 1e-5);
    }
  g_assert_cmpfloat_with_epsilon (ymax[0], 2.25, 1e-5);     /* the foot is at the front */
  g_assert_cmpfloat_with_epsilon (ymin[19], -2.25, 1e-5);   /* the top step meets the upper floor */
  /* Blondel's comfort rule: 2 risers + 1 going within 0.55..0.70 m. */
  double blondel = 2 * 0.175 + 0.225;
  g_assert_cmpfloat (blondel, >=, 0.55);
  g_assert_cmpfloat (blondel, <=, 0.70);
}

static void
test_deterministic (void)
{
  g_autoptr (PlCatalog) a = pl_catalog_new ();
  g_autoptr (PlCatalog) b = pl_catalog_new ();
  g_assert_cmpuint (pl_catalog_n_types (a), ==, pl_catalog_n_types (b));
  for (guint i = 0; i < pl_catalog_n_types (a); i++)
    {
      const PlFurnitureType *s = pl_catalog_get (a, i), *t = pl_catalog_get (b, i);
      g_assert_cmpstr (s->name, ==, t->name);
      g_assert_cmpstr (s->label, ==, t->label);
      g_assert_cmpuint (s->mesh.vertices.n, ==, t->mesh.vertices.n);
      g_assert_cmpuint (s->mesh.indices.n, ==, t->mesh.indices.n);
      g_assert_cmpmem (s->mesh.vertices.v, s->mesh.vertices.n * sizeof (PlVertex), t->mesh.vertices.v,
                       t->mesh.vertices.n * sizeof (PlVertex));
      g_assert_cmpmem (s->mesh.indices.v, s->mesh.indices.n * sizeof (guint32), t->mesh.indices.v,
                       t->mesh.indices.n * sizeof (guint32));
      g_assert_cmpmem (&s->half_extent, sizeof s->half_extent, &t->half_extent, sizeof t->half_extent);
      g_assert_cmpfloat (s->height, ==, t->height);
      g_assert_cmpfloat (s->top_height, ==, t->top_height);
      g_assert_cmpmem (&s->top_half_extent, sizeof s->top_half_extent, &t->top_half_extent,
                       sizeof t->top_half_extent);
    }
}

typedef struct { PlVec3 scale; double yaw; PlVec3 offset; } Placement;

/* Placing every type as a scene does — rotated, scaled, mirrored — keeps it
 * closed, outward and consistently shaded. */
static void
test_placed (void)
{
  const Placement cases[] = {
    { { 1, 1, 1 }, 1.1, { 12.5, -3.25, 3.5 } },
    { { 1.2, 0.8, 1.1 }, -2.5, { 0, 0, 0 } },
    { { -1, 1, 1 }, 0.5, { 4, 4, 0 } },
    { { 1, -1, 1 }, G_PI, { -4, 2, 0 } },
    { { -0.9, -1.1, 1.0 }, 3.0, { 1, 1, 0 } },
  };
  g_autoptr (PlCatalog) c = pl_catalog_new ();
  for (guint i = 0; i < pl_catalog_n_types (c); i++)
    {
      const PlFurnitureType *t = pl_catalog_get (c, i);
      double v0;
      mc_check_outward (&t->mesh, t->name, 0, &v0);
      for (guint k = 0; k < G_N_ELEMENTS (cases); k++)
        {
          const Placement *p = &cases[k];
          PlMesh m = { 0 };
          pl_mesh_append_transformed (&m, &t->mesh, p->scale, p->yaw, p->offset);
          g_autofree char *what = g_strdup_printf ("%s placed #%u", t->name, k);
          mc_check_hygiene (&m, what);
          mc_check_closed (&m, what, NULL);
          double v;
          mc_check_outward (&m, what, 0, &v);
          double det = fabs (p->scale.x * p->scale.y * p->scale.z);
          g_assert_cmpfloat_with_epsilon (v, det * v0, 1e-3 * det * v0);
          /* The placed footprint stays within the rotated, scaled half extents. */
          PlBox3 b = pl_mesh_bounds (&m);
          double hx = t->half_extent.x * fabs (p->scale.x), hy = t->half_extent.y * fabs (p->scale.y);
          double r = hypot (hx, hy) + 1e-5;
          g_assert_cmpfloat (b.max.x - p->offset.x, <=, r);
          g_assert_cmpfloat (p->offset.x - b.min.x, <=, r);
          g_assert_cmpfloat_with_epsilon (b.max.z - p->offset.z, t->height * p->scale.z, 1e-4);
          pl_mesh_clear (&m);
        }
    }
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/catalog/names", test_names);
  g_test_add_func ("/catalog/lookup", test_lookup);
  g_test_add_func ("/catalog/refcount", test_refcount);
  g_test_add_func ("/catalog/hygiene", test_hygiene);
  g_test_add_func ("/catalog/extents", test_extents);
  g_test_add_func ("/catalog/top-surfaces", test_top_surfaces);
  g_test_add_func ("/catalog/sizes", test_sizes);
  g_test_add_func ("/catalog/staircase", test_staircase);
  g_test_add_func ("/catalog/deterministic", test_deterministic);
  g_test_add_func ("/catalog/placed", test_placed);
  return g_test_run ();
}
