/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "test-vfc"
#include "config.h"

#include <math.h>

#include "pl-model.h"
#include "pl-vfc.h"
#include "pl-dv.h"
#include "cull-fixtures.h"

static void
test_method_names (void)
{
  static const char *const names[] = { "none", "vfc-box", "vfc-circle", "pvs+vfc", "dv-object", "dv-polygon" };
  G_STATIC_ASSERT (G_N_ELEMENTS (names) == PL_CULL_N_METHODS);
  for (guint i = 0; i < PL_CULL_N_METHODS; i++)
    {
      PlCullMethod m;
      g_assert_cmpstr (pl_cull_method_name ((PlCullMethod) i), ==, names[i]);
      g_assert_true (pl_cull_method_from_name (names[i], &m));
      g_assert_cmpint (m, ==, i);
    }
  g_assert_false (pl_cull_method_from_name ("vfc", NULL));
  g_assert_false (pl_cull_method_from_name (NULL, NULL));
  g_assert_null (pl_cull_method_name (PL_CULL_N_METHODS));
}

/* Objects placed at worked-out distances from the bounds of the view from
 * (2,10) along +x with a 60° fov (see each comment). */
static PlScene *
bounds_scene (PlCatalog *cat)
{
  PlScene *s = pl_scene_new (cat);
  pl_scene_add_storey (s, "ground", 0, 3);
  fx_rect (s, 0, 0, 0, 20, 20);
  double c30 = cos (G_PI / 6), s30 = sin (G_PI / 6);
  fx_object (s, "plant", 0, 10, 10, 0, 0);   /* 0: straight ahead */
  fx_object (s, "plant", 0, 1, 10, 0, 0);    /* 1: behind the eye */
  /* 2: a desk 0.82 m outside the left bound: its footprint reaches 0.746 m
   * towards the bound, its circle 0.894 m. */
  fx_object (s, "desk", 0, 2 + 8 * c30 - 0.82 * s30, 10 + 8 * s30 + 0.82 * c30, 0, 0);
  /* 3: a bookshelf at 45° 0.54 m outside the right bound: footprint 0.48 m,
   * circle 0.483 m, world AABB 0.604 m. */
  fx_object (s, "bookshelf", 0, 2 + 8 * c30 - 0.54 * s30, 10 - 8 * s30 - 0.54 * c30, 0, G_PI / 4);
  pl_scene_finish (s);
  return s;
}

static void
test_box_vs_circle (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  g_autoptr (PlScene) s = bounds_scene (cat);
  g_autoptr (PlCuller) c = pl_culler_new (s, NULL);
  PlView v = fx_view (2, 10, 0, 60);
  PlWedge w;
  pl_wedge_from_view (&v, &w);
  static const gboolean box[] = { TRUE, FALSE, FALSE, FALSE };
  static const gboolean circle[] = { TRUE, FALSE, TRUE, FALSE };
  static const gboolean aabb[] = { TRUE, FALSE, FALSE, TRUE };
  PlVisibleSet vb, vc;
  pl_visible_set_init (&vb, s);
  pl_visible_set_init (&vc, s);
  g_assert_true (pl_culler_run (c, PL_CULL_VFC_BOX, &v, &vb, NULL));
  g_assert_true (pl_culler_run (c, PL_CULL_VFC_CIRCLE, &v, &vc, NULL));
  for (guint o = 0; o < 4; o++)
    {
      g_assert_cmpint (pl_vfc_object_box (&w, &s->objects.v[o]), ==, box[o]);
      g_assert_cmpint (pl_vfc_object_circle (&w, &s->objects.v[o]), ==, circle[o]);
      g_assert_cmpint (pl_vfc_object_aabb (&w, &s->objects.v[o]), ==, aabb[o]);
      g_assert_cmpint (pl_bitset_get (&vb.objects, o), ==, box[o]);
      g_assert_cmpint (pl_bitset_get (&vc.objects, o), ==, circle[o]);
    }
  g_assert_cmpuint (vb.stats.objects_tested, ==, 4);
  g_assert_cmpuint (vb.stats.objects_accepted, ==, 1);
  g_assert_cmpuint (vc.stats.objects_accepted, ==, 2);
  pl_visible_set_clear (&vb);
  pl_visible_set_clear (&vc);
}

/* A [0,4]² (0) and B [4,8]x[0,4] (1) on the ground floor with a closed door
 * between them (opening 0); C [0,4]² (2) upstairs. */
static PlScene *
storeys_scene (PlCatalog *cat)
{
  PlScene *s = pl_scene_new (cat);
  pl_scene_add_storey (s, "ground", 0, 3);
  pl_scene_add_storey (s, "first", 3, 3);
  guint a = fx_rect (s, 0, 0, 0, 4, 4), b = fx_rect (s, 0, 4, 0, 8, 4);
  fx_rect (s, 1, 0, 0, 4, 4);
  fx_door (s, 0, pl_vec2 (4, 0), pl_vec2 (4, 4), 1.5, 1, FALSE, a, b);
  pl_scene_add_wall (s, 0, pl_vec2 (0, 0), pl_vec2 (8, 0), 0.2, 3);
  pl_scene_add_wall (s, 1, pl_vec2 (0, 0), pl_vec2 (4, 0), 0.2, 3);
  fx_object (s, "plant", 0, 6, 2, 0, 0);
  fx_object (s, "plant", 1, 2, 2, 3, 0);
  pl_scene_finish (s);
  return s;
}

static guint
expected_triangles (const PlModel *m, const PlVisibleSet *set)
{
  guint n = 0;
  for (guint i = 0; i < m->n_cells; i++)
    if (pl_bitset_get (&set->cells, i))
      n += m->cell_tris[i].count;
  for (guint i = 0; i < m->n_openings; i++)
    if (pl_bitset_get (&set->doors, i))
      n += m->door_tris[i].count;
  for (guint i = 0; i < m->n_objects; i++)
    if (pl_bitset_get (&set->objects, i))
      n += m->object_tris[i].count;
  return n;
}

static void
test_cells_and_doors (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  g_autoptr (PlScene) s = storeys_scene (cat);
  g_autoptr (PlModel) m = pl_model_build (s);
  g_autoptr (PlCuller) c = pl_culler_new (s, m);
  struct { double x, y, yaw; guint storey; gboolean cells[3], door; } cases[] = {
    { 1, 2, G_PI, 0, { TRUE, FALSE, TRUE }, TRUE },   /* C lies in the frustum too */
    { 1, 2, 0, 0, { TRUE, TRUE, TRUE }, TRUE },
    { 7, 2, 0, 0, { FALSE, TRUE, FALSE }, TRUE },     /* the leaf is drawn with B */
    { -5, 2, G_PI, 0, { FALSE, FALSE, FALSE }, FALSE },
  };
  PlVisibleSet set;
  pl_visible_set_init (&set, s);
  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    {
      PlView v = fx_view (cases[i].x, cases[i].y, cases[i].yaw, 60);
      v.storey = cases[i].storey;
      for (PlCullMethod meth = PL_CULL_VFC_BOX; meth <= PL_CULL_VFC_CIRCLE; meth++)
        {
          g_assert_true (pl_culler_run (c, meth, &v, &set, NULL));
          for (guint k = 0; k < 3; k++)
            g_assert_cmpint (pl_bitset_get (&set.cells, k), ==, cases[i].cells[k]);
          g_assert_cmpint (pl_bitset_get (&set.doors, 0), ==, cases[i].door);
          g_assert_cmpuint (set.stats.cells_visited, ==, 3);
          g_assert_cmpuint (set.stats.triangles_drawn, ==, expected_triangles (m, &set));
          g_assert_false (set.polygon_level);
        }
    }
  pl_visible_set_clear (&set);
}

static void
test_none (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  g_autoptr (PlScene) s = storeys_scene (cat);
  g_autoptr (PlModel) m = pl_model_build (s);
  g_autoptr (PlCuller) c = pl_culler_new (s, m);
  PlVisibleSet set;
  /* A set made for no scene at all is fitted by the run. */
  memset (&set, 0, sizeof set);
  PlView v = fx_view (-50, -50, 0, 10);
  g_assert_true (pl_culler_run (c, PL_CULL_NONE, &v, &set, NULL));
  g_assert_cmpuint (pl_bitset_count (&set.cells), ==, 3);
  g_assert_cmpuint (pl_bitset_count (&set.objects), ==, 2);
  g_assert_cmpuint (pl_bitset_count (&set.doors), ==, 1);
  g_assert_cmpuint (set.stats.objects_accepted, ==, 2);
  g_assert_cmpuint (set.stats.triangles_drawn, ==, pl_model_n_triangles (m));
  pl_visible_set_clear (&set);
}

/* pvs+vfc without a PVS falls back to vfc-box and says so; with the eye in
 * no cell it also returns FALSE. */
static void
test_pvs_fallback (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  g_autoptr (PlScene) s = storeys_scene (cat);
  g_autoptr (PlCuller) c = pl_culler_new (s, NULL);
  PlVisibleSet a, b;
  pl_visible_set_init (&a, s);
  pl_visible_set_init (&b, s);
  PlView v = fx_view (1, 2, 0, 60);
  g_assert_true (pl_culler_run (c, PL_CULL_PVS_VFC, &v, &a, NULL));
  g_assert_cmpint (a.method, ==, PL_CULL_VFC_BOX);
  g_assert_true (pl_culler_run (c, PL_CULL_VFC_BOX, &v, &b, NULL));
  g_assert_true (fx_bitset_subset (&a.objects, &b.objects) && fx_bitset_subset (&b.objects, &a.objects));
  g_assert_true (fx_bitset_subset (&a.cells, &b.cells) && fx_bitset_subset (&b.cells, &a.cells));
  PlView out = fx_view (-5, 2, 0, 60);
  g_assert_false (pl_culler_run (c, PL_CULL_PVS_VFC, &out, &a, NULL));
  g_assert_cmpint (a.method, ==, PL_CULL_VFC_BOX);
  pl_visible_set_clear (&a);
  pl_visible_set_clear (&b);
}

/* The box test is conservative only if an object's mesh lies inside its
 * footprint rectangle and under its box: check every catalog type, rotated
 * and scaled, in the built model. */
static void
test_footprint_contains_mesh (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  g_autoptr (PlScene) s = pl_scene_new (cat);
  pl_scene_add_storey (s, "ground", 0, 3);
  fx_rect (s, 0, 0, 0, 100, 10);
  for (guint t = 0; t < pl_catalog_n_types (cat); t++)
    pl_scene_add_object (s, t, 0, pl_vec3 (3 + 5 * t, 5, 0), 0.3 + t, pl_vec3 (1.1, 0.9, 1));
  pl_scene_finish (s);
  g_autoptr (PlModel) m = pl_model_build (s);
  for (guint o = 0; o < s->objects.n; o++)
    {
      const PlObject *ob = &s->objects.v[o];
      /* Grow the footprint by 1 mm so that float vertices on its edge count as inside. */
      PlVec2 fp[4];
      for (guint k = 0; k < 4; k++)
        fp[k] = pl_vec2_add (ob->footprint[k], pl_vec2_scale (pl_vec2_sub (ob->footprint[k], ob->center), 1e-3));
      const PlRange *r = &m->object_verts[o];
      for (guint i = r->first; i < r->first + r->count; i++)
        {
          const float *p = m->mesh.vertices.v[i].position;
          if (pl_convex_contains (fp, 4, pl_vec2 (p[0], p[1])) < 0)
            g_error ("%s: vertex (%g, %g) outside its footprint",
                     pl_catalog_get (cat, ob->type)->name, p[0], p[1]);
          g_assert_cmpfloat (p[2], <=, ob->box.max.z + 1e-4);
        }
    }
}

/* A warm frame reuses the set's memory. */
static void
test_warm_frame (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  g_autoptr (PlScene) s = storeys_scene (cat);
  g_autoptr (PlModel) m = pl_model_build (s);
  g_autoptr (PlCuller) c = pl_culler_new (s, m);
  PlVisibleSet set;
  pl_visible_set_init (&set, s);
  PlView v = fx_view (1, 2, 0, 60);
  g_assert_true (pl_culler_run (c, PL_CULL_DV_POLYGON, &v, &set, NULL));
  guint32 *poly = set.polygons.v;
  guint64 *words = set.objects.words;
  guint cap = set.polygons.cap, n = set.polygons.n;
  g_assert_cmpuint (n, >, 0);
  for (guint i = 0; i < 5; i++)
    {
      g_assert_true (pl_culler_run (c, PL_CULL_DV_POLYGON, &v, &set, NULL));
      g_assert_true (set.polygons.v == poly && set.objects.words == words);
      g_assert_cmpuint (set.polygons.cap, ==, cap);
      g_assert_cmpuint (set.polygons.n, ==, n);
    }
  pl_visible_set_clear (&set);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/cull/method-names", test_method_names);
  g_test_add_func ("/cull/vfc/box-vs-circle", test_box_vs_circle);
  g_test_add_func ("/cull/vfc/cells-and-doors", test_cells_and_doors);
  g_test_add_func ("/cull/vfc/none", test_none);
  g_test_add_func ("/cull/vfc/pvs-fallback", test_pvs_fallback);
  g_test_add_func ("/cull/vfc/footprint-contains-mesh", test_footprint_contains_mesh);
  g_test_add_func ("/cull/warm-frame", test_warm_frame);
  return g_test_run ();
}
