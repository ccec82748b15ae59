/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Tests of the building generators, the department's tour and the scene's
 * cell index. */
#define G_LOG_DOMAIN "test-generate"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-catalog.h"
#include "pl-generate.h"
#include "pl-scene-index.h"
#include "pl-generate-private.h"
#include "pl-geom.h"
#include "pl-model.h"
#include "pl-scene-io.h"

#define PAPER_TRIANGLES 104102

/* One department, generated once per run: most tests only read it. */
static PlScene *department;

static PlScene *
generate (const char *preset, guint64 seed, guint cells, guint objects, guint storeys)
{
  PlGenerateOptions o = { preset, seed, cells, objects, storeys };
  g_autoptr (GError) error = NULL;
  PlScene *s = pl_generate (&o, NULL, &error);
  g_assert_no_error (error);
  g_assert_nonnull (s);
  return s;
}

static const PlScene *
dept (void)
{
  if (department == NULL)
    department = generate ("department", 1, 0, 0, 0);
  return department;
}

/* ---- PRNG ------------------------------------------------------------- */

static void
test_rng (void)
{
  /* The first outputs of xoshiro256** seeded by splitmix64 from 1: a change
   * here changes every generated building. */
  PlRng r;
  pl_rng_init (&r, 1);
  guint64 first[3];
  for (guint i = 0; i < 3; i++)
    first[i] = pl_rng_next (&r);
  PlRng again;
  pl_rng_init (&again, 1);
  for (guint i = 0; i < 3; i++)
    g_assert_cmpuint (pl_rng_next (&again), ==, first[i]);
  g_assert_cmphex (first[0], ==, G_GUINT64_CONSTANT (0xb3f2af6d0fc710c5));
  PlRng other;
  pl_rng_init (&other, 2);
  g_assert_cmphex (pl_rng_next (&other), !=, first[0]);

  /* below() stays in range and reaches every value; uniform() in [0, 1). */
  guint seen[7] = { 0 };
  for (guint i = 0; i < 7000; i++)
    {
      guint v = pl_rng_below (&r, 7);
      g_assert_cmpuint (v, <, 7);
      seen[v]++;
      double u = pl_rng_uniform (&r);
      g_assert_true (u >= 0 && u < 1);
    }
  for (guint v = 0; v < 7; v++)
    g_assert_cmpuint (seen[v], >, 800);
}

/* ---- determinism and the committed files ------------------------------ */

static void
test_determinism (void)
{
  const struct { const char *preset; guint64 seed; guint cells; guint storeys; } cases[] = {
    { "department", 1, 0, 0 }, { "department", 7, 0, 0 }, { "grid", 1, 100, 0 }, { "grid", 3, 120, 2 },
  };
  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    {
      g_autoptr (PlScene) a = generate (cases[i].preset, cases[i].seed, cases[i].cells, 0, cases[i].storeys);
      g_autoptr (PlScene) b = generate (cases[i].preset, cases[i].seed, cases[i].cells, 0, cases[i].storeys);
      gsize la, lb;
      g_autofree char *da = pl_scene_to_data (a, &la);
      g_autofree char *db = pl_scene_to_data (b, &lb);
      g_assert_cmpuint (la, ==, lb);
      g_assert_true (memcmp (da, db, la) == 0);
    }
  /* Another seed gives another building (door states, furniture). */
  g_autoptr (PlScene) c = generate ("department", 2, 0, 0, 0);
  gsize l1, l2;
  g_autofree char *d1 = pl_scene_to_data (dept (), &l1);
  g_autofree char *d2 = pl_scene_to_data (c, &l2);
  g_assert_false (l1 == l2 && memcmp (d1, d2, l1) == 0);
}

static char *
read_resource (const char *rel, gsize *len)
{
  const char *src = g_getenv ("PL_SOURCE_DIR");
  g_autofree char *path = g_build_filename (src ? src : PL_SOURCE_DIR, rel, NULL);
  char *data = NULL;
  g_autoptr (GError) error = NULL;
  g_file_get_contents (path, &data, len, &error);
  g_assert_no_error (error);
  return data;
}

static void
test_committed_scene (void)
{
  gsize len, glen;
  g_autofree char *file = read_resource ("resources/scenes/department.json", &len);
  g_autofree char *gen = pl_scene_to_data (dept (), &glen);
  g_assert_cmpuint (glen, ==, len);
  g_assert_true (memcmp (gen, file, len) == 0);
}

static void
test_committed_tour (void)
{
  gsize len, glen;
  g_autofree char *file = read_resource ("resources/paths/department-tour.json", &len);
  g_autoptr (PlPath) tour = pl_generate_tour (dept ());
  g_assert_nonnull (tour);
  g_autofree char *gen = pl_path_to_data (tour, &glen);
  g_assert_cmpuint (glen, ==, len);
  g_assert_true (memcmp (gen, file, len) == 0);
}

/* ---- the department --------------------------------------------------- */

static void
test_department_counts (void)
{
  const PlScene *s = dept ();
  g_autoptr (GError) error = NULL;
  g_assert_true (pl_scene_validate (s, &error));
  g_assert_no_error (error);
  g_assert_cmpuint (s->storeys.n, ==, 2);
  g_assert_cmpuint (s->cells.n, ==, 47);
  /* Storey 1 stands on storey 0: elevation = elevation + height + slab. */
  g_assert_cmpfloat (s->storeys.v[1].elevation, >, s->storeys.v[0].elevation + s->storeys.v[0].height);

  guint kinds[2][4] = { { 0 } };
  for (guint i = 0; i < s->cells.n; i++)
    {
      const PlCell *c = &s->cells.v[i];
      kinds[c->storey][c->kind]++;
      /* The paper's cells are rectangles. */
      g_assert_cmpuint (c->polygon.n, ==, 4);
      for (guint k = 0; k < 4; k++)
        {
          PlVec2 a = c->polygon.v[k], b = c->polygon.v[(k + 1) % 4];
          g_assert_true (a.x == b.x || a.y == b.y);
        }
    }
  for (guint st = 0; st < 2; st++)
    {
      g_assert_cmpuint (kinds[st][PL_CELL_ROOM], >=, 10);
      g_assert_cmpuint (kinds[st][PL_CELL_CORRIDOR], >=, 2);
      g_assert_cmpuint (kinds[st][PL_CELL_OPEN_AREA], >=, 1);
      g_assert_cmpuint (kinds[st][PL_CELL_STAIRWELL], ==, 1);
    }

  guint portals[4] = { 0 }, doors = 0, closed = 0, ext_windows = 0;
  for (guint p = 0; p < s->portals.n; p++)
    {
      const PlPortal *po = &s->portals.v[p];
      portals[po->kind]++;
      if (po->kind == PL_PORTAL_STAIR)
        {
          g_assert_cmpuint (s->cells.v[po->cell[0]].storey, ==, 0);
          g_assert_cmpuint (s->cells.v[po->cell[1]].storey, ==, 1);
          g_assert_cmpint (s->cells.v[po->cell[0]].kind, ==, PL_CELL_STAIRWELL);
          g_assert_cmpint (s->cells.v[po->cell[1]].kind, ==, PL_CELL_STAIRWELL);
          continue;
        }
      if (po->opening >= 0)
        {
          PlVec2 a, b;
          pl_scene_opening_segment (s, (guint) po->opening, &a, &b);
          g_assert_true (a.x == po->a.x && a.y == po->a.y && b.x == po->b.x && b.y == po->b.y);
        }
    }
  for (guint i = 0; i < s->openings.n; i++)
    {
      const PlOpening *op = &s->openings.v[i];
      gboolean has_portal = FALSE;
      for (guint p = 0; p < s->portals.n; p++)
        has_portal |= s->portals.v[p].opening == (gint) i;
      if (op->kind == PL_OPENING_DOOR && has_portal)
        {
          doors++;
          closed += !op->open;
        }
      ext_windows += op->kind == PL_OPENING_WINDOW && !has_portal;
    }
  g_assert_cmpuint (portals[PL_PORTAL_STAIR], ==, 1);
  g_assert_cmpuint (portals[PL_PORTAL_OPEN], >=, 3);
  g_assert_cmpuint (portals[PL_PORTAL_WINDOW], >=, 4);
  g_assert_cmpuint (ext_windows, >=, 40);
  g_assert_cmpuint (doors, >=, 40);
  /* About a fifth to a third of the doors are closed. */
  g_assert_cmpfloat ((double) closed / doors, >=, 0.15);
  g_assert_cmpfloat ((double) closed / doors, <=, 0.35);

  /* Figure 9: a straight run of corridor cells 40 m long or more, joined by
   * open portals, lined with at least 15 doors of which most are open. */
  guint best_doors = 0;
  double best_len = 0;
  for (guint st = 0; st < 2; st++)
    {
      double len = 0;
      guint n_doors = 0, n_open = 0;
      for (guint i = 0; i < s->cells.n; i++)
        {
          const PlCell *c = &s->cells.v[i];
          if (c->storey != st || c->kind != PL_CELL_CORRIDOR)
            continue;
          len += c->bounds.max.x - c->bounds.min.x;
          for (guint k = 0; k < c->portals.n; k++)
            {
              const PlPortal *po = &s->portals.v[c->portals.v[k]];
              if (po->kind == PL_PORTAL_DOOR)
                {
                  n_doors++;
                  n_open += s->openings.v[po->opening].open;
                }
            }
        }
      if (n_doors > best_doors)
        best_doors = n_doors, best_len = len;
      if (n_doors >= 15)
        g_assert_cmpuint (n_open * 3, >=, n_doors * 2);
    }
  g_assert_cmpuint (best_doors, >=, 15);
  g_assert_cmpfloat (best_len, >=, 40);

  /* The paper's model has 104,102 triangles; ours is within 5%. */
  g_autoptr (PlModel) m = pl_model_build (s);
  guint n = pl_model_n_triangles (m);
  g_test_message ("department: %u triangles (architecture %u, doors %u, objects %u)", n,
                  m->n_arch_triangles, m->n_door_triangles, m->n_object_triangles);
  g_assert_cmpfloat (fabs ((double) n - PAPER_TRIANGLES), <=, 0.05 * PAPER_TRIANGLES);

  /* Every cell is lit, about one light per 10 to 15 m^2 of floor. */
  double area = 0;
  for (guint i = 0; i < s->cells.n; i++)
    {
      const PlBox2 *b = &s->cells.v[i].bounds;
      area += (b->max.x - b->min.x) * (b->max.y - b->min.y);
      guint lights = 0;
      for (guint l = 0; l < s->lights.n; l++)
        {
          const PlLight *li = &s->lights.v[l];
          lights += li->storey == s->cells.v[i].storey &&
                    pl_convex_contains (s->cells.v[i].polygon.v, 4, pl_vec2 (li->position.x, li->position.y)) > 0;
        }
      g_assert_cmpuint (lights, >=, 1);
    }
  g_assert_cmpfloat (area / s->lights.n, >=, 10);
  g_assert_cmpfloat (area / s->lights.n, <=, 15);
}

/* TRUE when object o stands on object u's top surface. */
static gboolean
stands_on (const PlScene *s, const PlObject *o, const PlObject *u)
{
  const PlFurnitureType *t = pl_catalog_get (s->catalog, u->type);
  if (t->top_height <= 0 || fabs (u->position.z + t->top_height * u->scale.z - o->position.z) > 1e-9)
    return FALSE;
  for (guint k = 0; k < 4; k++)
    if (pl_convex_contains (u->footprint, 4, o->footprint[k]) < 0)
      return FALSE;
  return TRUE;
}

/* The rectangle a wall occupies in the plan. */
static void
wall_rect (const PlWall *w, PlVec2 out[4])
{
  PlVec2 d = pl_vec2_sub (w->b, w->a);
  double len = sqrt (pl_vec2_dot (d, d));
  PlVec2 n = pl_vec2_scale (pl_vec2 (-d.y, d.x), w->thickness / 2 / len);
  out[0] = pl_vec2_sub (w->a, n);
  out[1] = pl_vec2_sub (w->b, n);
  out[2] = pl_vec2_add (w->b, n);
  out[3] = pl_vec2_add (w->a, n);
}

/* The plan rectangle an open door's leaf sweeps: the square on its swing
 * side between the hinge and the leaf's open position. */
static gboolean
door_swing (const PlScene *s, guint opening, PlVec2 out[4])
{
  const PlOpening *op = &s->openings.v[opening];
  if (op->kind != PL_OPENING_DOOR || !op->open)
    return FALSE;
  PlVec2 a, b;
  pl_scene_opening_segment (s, opening, &a, &b);
  const PlWall *w = &s->walls.v[op->wall];
  PlVec2 d = pl_vec2_sub (w->b, w->a);
  double len = sqrt (pl_vec2_dot (d, d));
  PlVec2 n = pl_vec2_scale (pl_vec2 (-d.y, d.x), op->swing / len * op->width);
  PlVec2 q[4] = { a, b, pl_vec2_add (b, n), pl_vec2_add (a, n) };
  /* Counter-clockwise whichever side the leaf swings to. */
  for (guint k = 0; k < 4; k++)
    out[k] = q[op->swing > 0 ? k : 3 - k];
  return TRUE;
}

/* Objects never overlap each other (a piece on another's top excepted),
 * walls or open door leaves, and each lies inside a cell of its storey. */
static void
check_furniture (const PlScene *s, gboolean every_room)
{
  for (guint i = 0; i < s->objects.n; i++)
    {
      const PlObject *o = &s->objects.v[i];
      g_assert_cmpuint (o->cells.n, >=, 1);
      /* Inside its cell: all four corners in the one cell it belongs to. */
      g_assert_cmpuint (o->cells.n, ==, 1);
      const PlCell *c = &s->cells.v[o->cells.v[0]];
      for (guint k = 0; k < 4; k++)
        g_assert_cmpint (pl_convex_contains (c->polygon.v, c->polygon.n, o->footprint[k]), >=, 0);
      double floor_z = pl_scene_floor_z (s, o->storey);
      if (o->position.z != floor_z)
        {
          gboolean supported = FALSE;
          for (guint k = 0; k < c->objects.n && !supported; k++)
            supported = stands_on (s, o, &s->objects.v[c->objects.v[k]]);
          g_assert_true (supported);
        }
    }
  for (guint ci = 0; ci < s->cells.n; ci++)
    {
      const PlCell *c = &s->cells.v[ci];
      if (every_room && c->kind == PL_CELL_ROOM)
        g_assert_cmpuint (c->objects.n, >=, 1);
      for (guint a = 0; a < c->objects.n; a++)
        for (guint b = a + 1; b < c->objects.n; b++)
          {
            const PlObject *oa = &s->objects.v[c->objects.v[a]], *ob = &s->objects.v[c->objects.v[b]];
            if (!pl_convex_overlap (oa->footprint, 4, ob->footprint, 4))
              continue;
            if (stands_on (s, oa, ob) || stands_on (s, ob, oa))
              continue;
            g_error ("objects %u and %u overlap in %s", c->objects.v[a], c->objects.v[b], c->name);
          }
    }
  /* Walls and door leaves, through the cell index (walls by their box). */
  g_autoptr (PlCellIndex) idx = pl_cell_index_new (s);
  for (guint w = 0; w < s->walls.n; w++)
    {
      const PlWall *wall = &s->walls.v[w];
      PlVec2 r[4];
      wall_rect (wall, r);
      PlBox2 box = pl_box2_empty ();
      for (guint k = 0; k < 4; k++)
        pl_box2_add (&box, r[k]);
      const guint *cells;
      guint n = pl_cell_index_query (idx, wall->storey, &box, &cells);
      for (guint k = 0; k < n; k++)
        {
          const PlCell *c = &s->cells.v[cells[k]];
          for (guint j = 0; j < c->objects.n; j++)
            g_assert_false (pl_convex_overlap (r, 4, s->objects.v[c->objects.v[j]].footprint, 4));
        }
    }
  for (guint i = 0; i < s->openings.n; i++)
    {
      PlVec2 q[4];
      if (!door_swing (s, i, q))
        continue;
      PlBox2 box = pl_box2_empty ();
      for (guint k = 0; k < 4; k++)
        pl_box2_add (&box, q[k]);
      const guint *cells;
      guint n = pl_cell_index_query (idx, s->walls.v[s->openings.v[i].wall].storey, &box, &cells);
      for (guint k = 0; k < n; k++)
        {
          const PlCell *c = &s->cells.v[cells[k]];
          for (guint j = 0; j < c->objects.n; j++)
            g_assert_false (pl_convex_overlap (q, 4, s->objects.v[c->objects.v[j]].footprint, 4));
        }
    }
}

static void
test_department_furniture (void)
{
  const PlScene *s = dept ();
  check_furniture (s, TRUE);
  for (guint64 seed = 2; seed <= 4; seed++)
    {
      g_autoptr (PlScene) other = generate ("department", seed, 0, 0, 0);
      g_autoptr (GError) error = NULL;
      g_assert_true (pl_scene_validate (other, &error));
      check_furniture (other, TRUE);
    }
  /* Kinds a department needs, and the staircase in the lower stairwell. */
  const char *const needed[] = { "desk", "office-chair", "chair", "table", "bookshelf", "computer",
                                 "whiteboard", "sofa", "plant", "staircase" };
  for (guint k = 0; k < G_N_ELEMENTS (needed); k++)
    {
      guint type, n = 0;
      g_assert_true (pl_catalog_lookup (s->catalog, needed[k], &type));
      for (guint i = 0; i < s->objects.n; i++)
        n += s->objects.v[i].type == type;
      g_assert_cmpuint (n, >=, 1);
      if (strcmp (needed[k], "staircase") == 0)
        {
          g_assert_cmpuint (n, ==, 1);
          for (guint i = 0; i < s->objects.n; i++)
            if (s->objects.v[i].type == type)
              {
                const PlObject *o = &s->objects.v[i];
                g_assert_cmpint (s->cells.v[o->cells.v[0]].kind, ==, PL_CELL_STAIRWELL);
                /* It climbs from floor to floor. */
                g_assert_cmpfloat (fabs (o->box.max.z - pl_scene_floor_z (s, 1)), <, 1e-9);
              }
        }
    }
  /* Every desk in an office has a computer on it and a chair before it. */
  guint desk, computer, office_chair;
  g_assert_true (pl_catalog_lookup (s->catalog, "desk", &desk));
  g_assert_true (pl_catalog_lookup (s->catalog, "computer", &computer));
  g_assert_true (pl_catalog_lookup (s->catalog, "office-chair", &office_chair));
  for (guint ci = 0; ci < s->cells.n; ci++)
    {
      const PlCell *c = &s->cells.v[ci];
      if (!g_str_has_prefix (c->name, "Office"))
        continue;
      guint n[3] = { 0 };
      for (guint k = 0; k < c->objects.n; k++)
        {
          guint t = s->objects.v[c->objects.v[k]].type;
          n[0] += t == desk, n[1] += t == computer, n[2] += t == office_chair;
        }
      g_assert_cmpuint (n[0], ==, 1);
      g_assert_cmpuint (n[1], ==, 1);
      g_assert_cmpuint (n[2], ==, 1);
    }
}

/* ---- the grid --------------------------------------------------------- */

static void
check_grid (guint cells, guint objects, guint storeys)
{
  g_autoptr (PlScene) s = generate ("grid", 1, cells, objects, storeys);
  g_autoptr (GError) error = NULL;
  g_assert_true (pl_scene_validate (s, &error));
  g_assert_no_error (error);
  g_assert_cmpuint (s->cells.n, ==, cells);
  g_assert_cmpuint (s->storeys.n, ==, storeys ? storeys : 1);
  guint rooms = 0, stairs = 0, closed = 0, doors = 0;
  for (guint i = 0; i < s->cells.n; i++)
    rooms += s->cells.v[i].kind == PL_CELL_ROOM;
  for (guint p = 0; p < s->portals.n; p++)
    {
      const PlPortal *po = &s->portals.v[p];
      stairs += po->kind == PL_PORTAL_STAIR;
      if (po->kind == PL_PORTAL_DOOR)
        doors++, closed += !s->openings.v[po->opening].open;
    }
  g_assert_cmpuint (stairs, ==, storeys ? storeys - 1 : 0);
  g_assert_cmpuint (closed, >, 0);
  g_assert_cmpuint (closed, <, doors / 2);
  double want = objects ? objects : 10.0 * rooms;
  g_test_message ("grid %u cells: %u objects (wanted %.0f)", cells, s->objects.n, want);
  g_assert_cmpfloat (fabs (s->objects.n - want), <=, 0.1 * want);
  check_furniture (s, TRUE);
  /* Every cell can be reached from cell 0 through portals. */
  guint *seen = g_new0 (guint, s->cells.n), *stack = g_new (guint, s->cells.n), n = 0, top = 0;
  seen[0] = 1;
  stack[top++] = 0;
  while (top > 0)
    {
      guint c = stack[--top];
      n++;
      for (guint k = 0; k < s->cells.v[c].portals.n; k++)
        {
          guint o = pl_portal_other (&s->portals.v[s->cells.v[c].portals.v[k]], c);
          if (!seen[o])
            seen[o] = 1, stack[top++] = o;
        }
    }
  g_assert_cmpuint (n, ==, s->cells.n);
  g_free (seen);
  g_free (stack);
}

static void
test_grid_100 (void)
{
  check_grid (100, 0, 0);
}

static void
test_grid_1000 (void)
{
  check_grid (1000, 0, 0);
}

static void
test_grid_dense (void)
{
  /* A hundred objects a room: rooms grow to hold them. */
  check_grid (200, 18000, 0);
}

static void
test_grid_storeys (void)
{
  check_grid (300, 0, 3);
}

static void
test_errors (void)
{
  const struct { const char *preset; guint cells, storeys; gint code; } cases[] = {
    { "castle", 0, 0, PL_GENERATE_ERROR_PRESET },
    { "grid", 3, 0, PL_GENERATE_ERROR_SIZE },
    { "grid", 10, 3, PL_GENERATE_ERROR_SIZE },
    { "grid", 100, 200, PL_GENERATE_ERROR_SIZE },
  };
  /* A million objects in a dozen rooms is refused, not attempted. */
  PlGenerateOptions dense = { "grid", 1, 16, 1000000, 0 };
  g_autoptr (GError) dense_error = NULL;
  g_assert_null (pl_generate (&dense, NULL, &dense_error));
  g_assert_error (dense_error, PL_GENERATE_ERROR, PL_GENERATE_ERROR_SIZE);
  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    {
      PlGenerateOptions o = { cases[i].preset, 1, cases[i].cells, 0, cases[i].storeys };
      g_autoptr (GError) error = NULL;
      PlScene *s = pl_generate (&o, NULL, &error);
      g_assert_null (s);
      g_assert_error (error, PL_GENERATE_ERROR, cases[i].code);
    }
}

/* ---- the cell index --------------------------------------------------- */

static void
assert_same_derived (const PlScene *a, const PlScene *b)
{
  g_assert_cmpuint (a->cells.n, ==, b->cells.n);
  for (guint i = 0; i < a->cells.n; i++)
    {
      const PlCell *ca = &a->cells.v[i], *cb = &b->cells.v[i];
      g_assert_true (memcmp (&ca->bounds, &cb->bounds, sizeof ca->bounds) == 0);
      g_assert_cmpuint (ca->portals.n, ==, cb->portals.n);
      g_assert_cmpuint (ca->objects.n, ==, cb->objects.n);
      g_assert_true (ca->objects.n == 0 || memcmp (ca->objects.v, cb->objects.v, ca->objects.n * sizeof (guint)) == 0);
      g_assert_true (ca->portals.n == 0 || memcmp (ca->portals.v, cb->portals.v, ca->portals.n * sizeof (guint)) == 0);
      g_assert_cmpint (ca->has_floor, ==, cb->has_floor);
      g_assert_cmpint (ca->has_ceiling, ==, cb->has_ceiling);
    }
  for (guint i = 0; i < a->objects.n; i++)
    {
      const PlObject *oa = &a->objects.v[i], *ob = &b->objects.v[i];
      g_assert_true (memcmp (&oa->box, &ob->box, sizeof oa->box) == 0);
      g_assert_true (memcmp (oa->footprint, ob->footprint, sizeof oa->footprint) == 0);
      g_assert_cmpfloat (oa->radius, ==, ob->radius);
      g_assert_cmpuint (oa->cells.n, ==, ob->cells.n);
      g_assert_true (oa->cells.n == 0 || memcmp (oa->cells.v, ob->cells.v, oa->cells.n * sizeof (guint)) == 0);
    }
}

static void
test_index_matches_finish (void)
{
  g_autoptr (PlScene) grid = generate ("grid", 5, 150, 0, 2);
  const PlScene *scenes[2] = { dept (), grid };
  for (guint k = 0; k < 2; k++)
    {
      g_autoptr (PlScene) plain = pl_scene_copy (scenes[k]);
      g_autoptr (PlScene) fast = pl_scene_copy (scenes[k]);
      /* Objects that straddle cells: move a few onto boundaries. */
      for (guint i = 0; i < plain->objects.n; i += 17)
        {
          const PlCell *c = &plain->cells.v[plain->objects.v[i].cells.v[0]];
          plain->objects.v[i].position.x = fast->objects.v[i].position.x = c->bounds.max.x;
        }
      /* finish() finds cells through the grid index; update_object() scans
       * every cell of the storey: both must agree exactly. */
      pl_scene_finish (fast);
      pl_scene_finish (plain);
      for (guint i = 0; i < plain->objects.n; i++)
        pl_scene_update_object (plain, i);
      assert_same_derived (plain, fast);
    }
}

/* ---- the tour --------------------------------------------------------- */

/* The storey whose floor the visitor stands on. */
static guint
eye_storey (const PlScene *s, PlVec3 eye)
{
  guint st = 0;
  for (guint k = 0; k < s->storeys.n; k++)
    if (pl_scene_floor_z (s, k) <= eye.z - 1.6 + 1e-6)
      st = k;
  return st;
}

/* TRUE when the step a→b may pass from cell c0 to cell c1: through an open
 * boundary, an open door or the stair portal whose segment it crosses. */
static gboolean
step_connects (const PlScene *s, guint c0, guint c1, PlVec2 a, PlVec2 b)
{
  for (guint k = 0; k < s->cells.v[c0].portals.n; k++)
    {
      guint p = s->cells.v[c0].portals.v[k];
      const PlPortal *po = &s->portals.v[p];
      if (pl_portal_other (po, c0) != c1 || po->kind == PL_PORTAL_WINDOW || !pl_scene_portal_passable (s, p))
        continue;
      if (po->kind == PL_PORTAL_STAIR || pl_segments_intersect (a, b, po->a, po->b))
        return TRUE;
    }
  return FALSE;
}

static void
check_tour (const PlScene *s)
{
  g_autoptr (PlPath) p = pl_generate_tour (s);
  g_assert_nonnull (p);
  g_autoptr (GError) error = NULL;
  g_assert_true (pl_path_validate (p, &error));
  g_assert_cmpstr (p->name, ==, "department-tour");
  g_assert_cmpuint (p->frames, ==, 1409);
  g_assert_cmpfloat (fabs (p->fov - G_PI / 3), <, 1e-12);

  /* Key frames: walking pace, the view along the walk. */
  double walked = 0;
  for (guint k = 1; k < p->keys.n; k++)
    {
      const PlKeyFrame *a = &p->keys.v[k - 1], *b = &p->keys.v[k];
      PlVec3 d = pl_vec3_sub (b->eye, a->eye);
      double len = sqrt (pl_vec3_dot (d, d));
      g_assert_cmpfloat (len / (b->t - a->t), <=, 1.2 + 1e-9);
      walked += len;
      if (hypot (d.x, d.y) > 0.05)
        {
          double heading = atan2 (d.y, d.x);
          g_assert_cmpfloat (fabs (remainder (a->yaw - heading, 2 * G_PI)), <, 1e-9);
          g_assert_cmpfloat (fabs (remainder (b->yaw - heading, 2 * G_PI)), <, 1e-9);
        }
    }
  g_assert_cmpfloat (walked, >, 80);

  guint stair_type;
  g_assert_true (pl_catalog_lookup (s->catalog, "staircase", &stair_type));
  guint prev[8], n_prev = 0, room_frames[2] = { 0 }, figure9 = 0;
  gboolean climbed = FALSE;
  PlVec3 prev_eye = { 0 };
  guint prev_storey = 0;
  for (guint f = 0; f < p->frames; f++)
    {
      PlVec3 eye;
      double yaw, pitch;
      pl_path_sample (p, f, &eye, &yaw, &pitch);
      guint st = eye_storey (s, eye);
      PlVec2 q = pl_vec2 (eye.x, eye.y);
      guint cur[8];
      guint n = pl_scene_locate (s, st, q, cur, G_N_ELEMENTS (cur));
      g_assert_cmpuint (n, >=, 1);
      /* At eye height except on the stairs, where it rises with the steps. */
      gboolean in_stairwell = FALSE;
      for (guint k = 0; k < n; k++)
        in_stairwell |= s->cells.v[cur[k]].kind == PL_CELL_STAIRWELL;
      if (!in_stairwell)
        g_assert_cmpfloat (fabs (eye.z - pl_scene_floor_z (s, st) - 1.6), <, 1e-9);
      climbed |= in_stairwell && eye.z > pl_scene_floor_z (s, 0) + 1.6 + 1.0;
      for (guint k = 0; k < n; k++)
        {
          const PlCell *c = &s->cells.v[cur[k]];
          room_frames[st] += c->kind == PL_CELL_ROOM;
          figure9 += strcmp (c->name, "Corridor 1 west") == 0 && eye.x < c->bounds.min.x + 4 &&
                     fabs (remainder (yaw, 2 * G_PI)) < 0.05;
        }
      /* Clear of walls except in a doorway, and of furniture. */
      for (guint w = 0; w < s->walls.n; w++)
        {
          const PlWall *wall = &s->walls.v[w];
          if (wall->storey != st)
            continue;
          double clear = wall->thickness / 2 + 0.15;
          if (pl_point_segment_dist2 (wall->a, wall->b, q) >= clear * clear)
            continue;
          PlVec2 d = pl_vec2_sub (wall->b, wall->a);
          double len = sqrt (pl_vec2_dot (d, d));
          double u = pl_vec2_dot (pl_vec2_sub (q, wall->a), d) / len;
          gboolean doorway = FALSE;
          for (guint o = 0; o < s->openings.n; o++)
            {
              const PlOpening *op = &s->openings.v[o];
              doorway |= op->wall == w && op->kind == PL_OPENING_DOOR && op->open &&
                         u >= op->offset + 0.2 && u <= op->offset + op->width - 0.2;
            }
          g_assert_true (doorway);
        }
      for (guint k = 0; k < n; k++)
        {
          const PlCell *c = &s->cells.v[cur[k]];
          for (guint j = 0; j < c->objects.n; j++)
            {
              const PlObject *o = &s->objects.v[c->objects.v[j]];
              if (o->type != stair_type)
                g_assert_cmpint (pl_convex_contains (o->footprint, 4, q), <, 0);
            }
        }
      /* Connected to the previous frame: a shared cell or a passable portal
       * the step crosses. */
      if (f > 0)
        {
          gboolean ok = FALSE;
          for (guint a = 0; a < n_prev && !ok; a++)
            for (guint b = 0; b < n && !ok; b++)
              ok = prev[a] == cur[b] ||
                   step_connects (s, prev[a], cur[b], pl_vec2 (prev_eye.x, prev_eye.y), q);
          if (!ok)
            g_error ("tour frame %u (%g, %g, %g, storey %u) is not connected to frame %u (storey %u)",
                     f, eye.x, eye.y, eye.z, st, f - 1, prev_storey);
        }
      memcpy (prev, cur, n * sizeof (guint));
      n_prev = n;
      prev_eye = eye;
      prev_storey = st;
    }
  g_assert_true (climbed);
  g_assert_cmpuint (room_frames[0], >, 20);
  g_assert_cmpuint (room_frames[1], >, 20);
  /* The long look down the corridor lasts seconds. */
  double dt = (p->keys.v[p->keys.n - 1].t - p->keys.v[0].t) / (p->frames - 1);
  g_assert_cmpfloat (figure9 * dt, >=, 2.0);
}

static void
test_tour (void)
{
  check_tour (dept ());
  /* Other seeds close other doors: the tour adapts and stays valid. */
  for (guint64 seed = 2; seed <= 6; seed++)
    {
      g_autoptr (PlScene) s = generate ("department", seed, 0, 0, 0);
      check_tour (s);
    }
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/generate/rng", test_rng);
  g_test_add_func ("/generate/determinism", test_determinism);
  g_test_add_func ("/generate/department/committed-scene", test_committed_scene);
  g_test_add_func ("/generate/department/committed-tour", test_committed_tour);
  g_test_add_func ("/generate/department/counts", test_department_counts);
  g_test_add_func ("/generate/department/furniture", test_department_furniture);
  g_test_add_func ("/generate/grid/100", test_grid_100);
  g_test_add_func ("/generate/grid/1000", test_grid_1000);
  g_test_add_func ("/generate/grid/dense", test_grid_dense);
  g_test_add_func ("/generate/grid/storeys", test_grid_storeys);
  g_test_add_func ("/generate/errors", test_errors);
  g_test_add_func ("/scene/index/matches-finish", test_index_matches_finish);
  g_test_add_func ("/generate/tour", test_tour);
  int ret = g_test_run ();
  g_clear_pointer (&department, pl_scene_free);
  return ret;
}
