/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Scene and path files: exact round trip, canonical bytes, atomic save, and
 * corrupt input (truncated, wrong types, huge numbers, deep nesting, garbage)
 * that must give a located error and never crash. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>
#include <glib/gstdio.h>

#include "pl-scene-io.h"
#include "pl-json-locate.h"
#include "scene-sample.h"

static PlCatalog *catalog;

static char *
fixture_path (const char *name)
{
  const char *src = g_getenv ("PL_SOURCE_DIR");
  return g_build_filename (src ? src : PL_SOURCE_DIR, "tests", "fixtures", name, NULL);
}

static char *
read_fixture (const char *name, gsize *len)
{
  g_autofree char *path = fixture_path (name);
  g_autoptr (GError) error = NULL;
  char *data = NULL;
  g_assert_true (g_file_get_contents (path, &data, len, &error));
  g_assert_no_error (error);
  return data;
}

/* Bitwise equality, so -0 and 0 (or two NaNs) are told apart. */
static gboolean
same_double (double a, double b)
{
  return memcmp (&a, &b, sizeof a) == 0;
}

#define ASSERT_SAME(a, b) g_assert_true (same_double ((a), (b)))
#define ASSERT_SAME2(a, b) G_STMT_START { ASSERT_SAME ((a).x, (b).x); ASSERT_SAME ((a).y, (b).y); } G_STMT_END
#define ASSERT_SAME3(a, b) G_STMT_START { ASSERT_SAME2 (a, b); ASSERT_SAME ((a).z, (b).z); } G_STMT_END

static void
assert_paths_equal (const PlPath *p, const PlPath *q)
{
  g_assert_cmpstr (p->name, ==, q->name);
  ASSERT_SAME (p->fov, q->fov);
  g_assert_cmpuint (p->frames, ==, q->frames);
  g_assert_cmpuint (p->keys.n, ==, q->keys.n);
  for (guint k = 0; k < p->keys.n; k++)
    {
      ASSERT_SAME (p->keys.v[k].t, q->keys.v[k].t);
      ASSERT_SAME3 (p->keys.v[k].eye, q->keys.v[k].eye);
      ASSERT_SAME (p->keys.v[k].yaw, q->keys.v[k].yaw);
      ASSERT_SAME (p->keys.v[k].pitch, q->keys.v[k].pitch);
    }
}

/* Every primary field, and the derived membership that pl_scene_finish recomputes. */
static void
assert_scenes_equal (const PlScene *a, const PlScene *b)
{
  g_assert_cmpstr (a->name, ==, b->name);
  g_assert_cmpuint (a->storeys.n, ==, b->storeys.n);
  for (guint i = 0; i < a->storeys.n; i++)
    {
      g_assert_cmpstr (a->storeys.v[i].name, ==, b->storeys.v[i].name);
      ASSERT_SAME (a->storeys.v[i].elevation, b->storeys.v[i].elevation);
      ASSERT_SAME (a->storeys.v[i].height, b->storeys.v[i].height);
    }
  g_assert_cmpuint (a->walls.n, ==, b->walls.n);
  for (guint i = 0; i < a->walls.n; i++)
    {
      const PlWall *p = &a->walls.v[i], *q = &b->walls.v[i];
      g_assert_cmpuint (p->storey, ==, q->storey);
      ASSERT_SAME2 (p->a, q->a);
      ASSERT_SAME2 (p->b, q->b);
      ASSERT_SAME (p->thickness, q->thickness);
      ASSERT_SAME (p->height, q->height);
    }
  g_assert_cmpuint (a->openings.n, ==, b->openings.n);
  for (guint i = 0; i < a->openings.n; i++)
    {
      const PlOpening *p = &a->openings.v[i], *q = &b->openings.v[i];
      g_assert_cmpint (p->kind, ==, q->kind);
      g_assert_cmpuint (p->wall, ==, q->wall);
      ASSERT_SAME (p->offset, q->offset);
      ASSERT_SAME (p->width, q->width);
      ASSERT_SAME (p->sill, q->sill);
      ASSERT_SAME (p->head, q->head);
      g_assert_cmpint (p->open, ==, q->open);
      g_assert_cmpint (p->hinge, ==, q->hinge);
      g_assert_cmpint (p->swing, ==, q->swing);
    }
  g_assert_cmpuint (a->cells.n, ==, b->cells.n);
  for (guint i = 0; i < a->cells.n; i++)
    {
      const PlCell *p = &a->cells.v[i], *q = &b->cells.v[i];
      g_assert_cmpstr (p->name, ==, q->name);
      g_assert_cmpint (p->kind, ==, q->kind);
      g_assert_cmpuint (p->storey, ==, q->storey);
      g_assert_cmpuint (p->polygon.n, ==, q->polygon.n);
      for (guint k = 0; k < p->polygon.n; k++)
        ASSERT_SAME2 (p->polygon.v[k], q->polygon.v[k]);
      g_assert_cmpmem (p->portals.v, p->portals.n * sizeof (guint), q->portals.v, q->portals.n * sizeof (guint));
      g_assert_cmpmem (p->objects.v, p->objects.n * sizeof (guint), q->objects.v, q->objects.n * sizeof (guint));
      g_assert_cmpint (p->has_floor, ==, q->has_floor);
      g_assert_cmpint (p->has_ceiling, ==, q->has_ceiling);
    }
  g_assert_cmpuint (a->portals.n, ==, b->portals.n);
  for (guint i = 0; i < a->portals.n; i++)
    {
      const PlPortal *p = &a->portals.v[i], *q = &b->portals.v[i];
      g_assert_cmpint (p->kind, ==, q->kind);
      g_assert_cmpuint (p->cell[0], ==, q->cell[0]);
      g_assert_cmpuint (p->cell[1], ==, q->cell[1]);
      ASSERT_SAME2 (p->a, q->a);
      ASSERT_SAME2 (p->b, q->b);
      g_assert_cmpint (p->opening, ==, q->opening);
    }
  g_assert_cmpuint (a->objects.n, ==, b->objects.n);
  for (guint i = 0; i < a->objects.n; i++)
    {
      const PlObject *p = &a->objects.v[i], *q = &b->objects.v[i];
      g_assert_cmpuint (p->type, ==, q->type);
      g_assert_cmpuint (p->storey, ==, q->storey);
      ASSERT_SAME3 (p->position, q->position);
      ASSERT_SAME (p->yaw, q->yaw);
      ASSERT_SAME3 (p->scale, q->scale);
      g_assert_cmpmem (p->cells.v, p->cells.n * sizeof (guint), q->cells.v, q->cells.n * sizeof (guint));
    }
  g_assert_cmpuint (a->lights.n, ==, b->lights.n);
  for (guint i = 0; i < a->lights.n; i++)
    {
      const PlLight *p = &a->lights.v[i], *q = &b->lights.v[i];
      g_assert_cmpuint (p->storey, ==, q->storey);
      ASSERT_SAME3 (p->position, q->position);
      for (guint k = 0; k < 3; k++)
        ASSERT_SAME (p->color[k], q->color[k]);
      ASSERT_SAME (p->intensity, q->intensity);
    }
  g_assert_cmpuint (a->paths.n, ==, b->paths.n);
  for (guint i = 0; i < a->paths.n; i++)
    assert_paths_equal (a->paths.v[i], b->paths.v[i]);
}

static void
test_round_trip (void)
{
  g_autoptr (PlScene) s = sample_scene_new (catalog);
  g_autoptr (GError) error = NULL;
  g_assert_true (pl_scene_validate (s, &error));
  g_assert_no_error (error);

  gsize len1, len2;
  g_autofree char *d1 = pl_scene_to_data (s, &len1);
  g_assert_cmpuint (strlen (d1), ==, len1);
  g_autoptr (PlScene) s2 = pl_scene_load_from_data (d1, len1, "round.json", catalog, &error);
  g_assert_no_error (error);
  g_assert_nonnull (s2);
  assert_scenes_equal (s, s2);
  g_autofree char *d2 = pl_scene_to_data (s2, &len2);
  g_assert_cmpmem (d1, len1, d2, len2);

  /* The numbers a 15-digit printer gets wrong, and a negative zero, survive. */
  g_assert_nonnull (strstr (d1, "\"yaw\": 0.30000000000000004"));
  g_assert_nonnull (strstr (d1, "\"yaw\": -0,"));
  /* Integers print as integers. */
  g_assert_nonnull (strstr (d1, "\"frames\": 120,"));
  g_assert_nonnull (strstr (d1, "\"polygon\": [[0, 0], [4, 0], [4, 3], [0, 3]]"));
}

/* The committed fixture is the canonical form of the sample scene, so any
 * change to the format's layout shows up here first. */
static void
test_fixture_canonical (void)
{
  gsize flen, len;
  g_autofree char *file = read_fixture ("good.json", &flen);
  g_autoptr (PlScene) s = sample_scene_new (catalog);
  g_autofree char *data = pl_scene_to_data (s, &len);
  g_assert_cmpmem (file, flen, data, len);

  g_autoptr (GError) error = NULL;
  g_autofree char *path = fixture_path ("good.json");
  g_autoptr (PlScene) loaded = pl_scene_load (path, catalog, &error);
  g_assert_no_error (error);
  assert_scenes_equal (s, loaded);
}

/* Doubles that stress the shortest-exact printer, through a path file. */
static void
test_numbers_exact (void)
{
  const double values[] = {
    0.1 + 0.2, 1.0 / 3, 2.0 / 3, 1e-300, 5e-324, 2.2250738585072014e-308, -0.0, 0.0,
    8388607.5, 1e7, -1e7, 123456.78901234567, 0.1, 1.1, 9999999.999999998,
    nextafter (1.0, 2.0), nextafter (1.0, 0.0), -nextafter (3.2, 4.0), 4194303.9999999995,
    1e-7, 6.02214076e-5, 299792.458, -2.5,
  };
  g_autoptr (PlPath) p = pl_path_new ("numbers \\ \x01 \"q\" \x7f", 1.2, 3);
  for (guint i = 0; i < G_N_ELEMENTS (values); i++)
    pl_path_add_key (p, i, pl_vec3 (values[i], -values[i], values[(i + 1) % G_N_ELEMENTS (values)]),
                     values[i], fmod (values[i], 1.0));
  gsize len, len2;
  g_autofree char *d = pl_path_to_data (p, &len);
  g_autoptr (GError) error = NULL;
  g_autoptr (PlPath) q = pl_path_load_from_data (d, len, "numbers.json", &error);
  g_assert_no_error (error);
  assert_paths_equal (p, q);
  g_autofree char *d2 = pl_path_to_data (q, &len2);
  g_assert_cmpmem (d, len, d2, len2);
  g_assert_nonnull (strstr (d, "\"eye\": [0.30000000000000004, -0.30000000000000004,"));
  g_assert_nonnull (strstr (d, "[10000000, -10000000,"));
  g_assert_nonnull (strstr (d, "\"name\": \"numbers \\\\ \\u0001 \\\"q\\\" \x7f\","));
}

/* A value that is not finite (only possible in a scene that fails
 * validation) is written as null, which the loader then refuses by name. */
static void
test_non_finite_save (void)
{
  g_autoptr (PlScene) s = sample_scene_new (catalog);
  s->objects.v[0].yaw = NAN;
  gsize len;
  g_autofree char *d = pl_scene_to_data (s, &len);
  g_assert_nonnull (strstr (d, "\"yaw\": null,"));
  g_autoptr (GError) error = NULL;
  g_assert_null (pl_scene_load_from_data (d, len, "nan.json", catalog, &error));
  g_assert_cmpstr (error->message, ==, "nan.json:39:67: objects[0].yaw: expected a number, found null");
}

static void
test_path_file (void)
{
  g_autoptr (PlScene) s = sample_scene_new (catalog);
  const PlPath *p = s->paths.v[0];
  g_autofree char *dir = g_dir_make_tmp ("pl-io-XXXXXX", NULL);
  g_autofree char *file = g_build_filename (dir, "tour.json", NULL);
  g_autoptr (GError) error = NULL;
  g_assert_true (pl_path_save (p, file, &error));
  g_assert_no_error (error);
  g_autoptr (PlPath) q = pl_path_load (file, &error);
  g_assert_no_error (error);
  assert_paths_equal (p, q);

  gsize len;
  g_autofree char *data = pl_path_to_data (p, &len);
  g_assert_true (g_str_has_prefix (data, "{\n  \"format\": \"portolan-path\",\n  \"version\": 1,\n"
                                         "  \"name\": \"tour\",\n  \"fov\": 1.0471975511965976,\n"
                                         "  \"frames\": 120,\n  \"keys\": [\n    {\"t\": 0, "));
  /* A path file is not a scene file, and the other way round. */
  g_autoptr (PlScene) not_scene = pl_scene_load_from_data (data, len, "tour.json", catalog, &error);
  g_assert_null (not_scene);
  g_assert_error (error, PL_SCENE_ERROR, PL_SCENE_ERROR_FORMAT);
  g_assert_cmpstr (error->message, ==,
                   "tour.json:2:13: format: not a portolan-scene file (format is \"portolan-path\")");
  g_clear_error (&error);
  gsize slen;
  g_autofree char *sdata = pl_scene_to_data (s, &slen);
  g_autoptr (PlPath) not_path = pl_path_load_from_data (sdata, slen, "s.json", &error);
  g_assert_null (not_path);
  g_assert_error (error, PL_SCENE_ERROR, PL_SCENE_ERROR_FORMAT);
  g_clear_error (&error);

  /* A path file's own rules, located in it. */
  const char *bad = "{\"format\": \"portolan-path\", \"version\": 1, \"name\": \"x\", \"fov\": 1, \"frames\": 2,\n"
                    " \"keys\": [{\"t\": 1, \"eye\": [0, 0, 1]},\n          {\"t\": 1, \"eye\": [1, 0, 1]}]}\n";
  g_autoptr (PlPath) r = pl_path_load_from_data (bad, strlen (bad), "bad.json", &error);
  g_assert_null (r);
  g_assert_cmpstr (error->message, ==, "bad.json:3:17: keys[1].t: key times must increase (1 is not after 1)");
  g_remove (file);
  g_rmdir (dir);
}

static guint
count_entries (const char *dir)
{
  g_autoptr (GDir) d = g_dir_open (dir, 0, NULL);
  guint n = 0;
  g_assert_nonnull (d);
  while (g_dir_read_name (d) != NULL)
    n++;
  return n;
}

static void
test_atomic_save (void)
{
  g_autoptr (PlScene) s = sample_scene_new (catalog);
  g_autoptr (GError) error = NULL;
  g_autofree char *dir = g_dir_make_tmp ("pl-io-XXXXXX", &error);
  g_assert_no_error (error);
  g_autofree char *file = g_build_filename (dir, "scene.json", NULL);

  g_assert_true (pl_scene_save (s, file, &error));
  g_assert_no_error (error);
  g_assert_cmpuint (count_entries (dir), ==, 1);   /* no temporary file left behind */
  /* Overwriting an existing file replaces it whole. */
  g_assert_true (g_file_set_contents (file, "old contents", -1, NULL));
  g_assert_true (pl_scene_save (s, file, &error));
  g_assert_cmpuint (count_entries (dir), ==, 1);
  g_autoptr (PlScene) back = pl_scene_load (file, catalog, &error);
  g_assert_no_error (error);
  assert_scenes_equal (s, back);

  /* Into a missing directory: a clear error, nothing created anywhere. */
  g_autofree char *missing = g_build_filename (dir, "no-such-dir", "scene.json", NULL);
  g_assert_false (pl_scene_save (s, missing, &error));
  g_assert_error (error, PL_SCENE_ERROR, PL_SCENE_ERROR_IO);
  g_assert_true (g_str_has_prefix (error->message, missing));
  g_assert_nonnull (strstr (error->message, "cannot create a temporary file"));
  g_assert_nonnull (strstr (error->message, g_strerror (ENOENT)));
  g_clear_error (&error);
  g_assert_cmpuint (count_entries (dir), ==, 1);

  /* Onto a directory: the rename fails, the temporary file is removed, the directory stays. */
  g_autofree char *sub = g_build_filename (dir, "sub", NULL);
  g_assert_cmpint (g_mkdir (sub, 0700), ==, 0);
  g_assert_false (pl_scene_save (s, sub, &error));
  g_assert_error (error, PL_SCENE_ERROR, PL_SCENE_ERROR_IO);
  g_assert_nonnull (strstr (error->message, "cannot replace the file"));
  g_clear_error (&error);
  g_assert_cmpuint (count_entries (dir), ==, 2);
  g_assert_true (g_file_test (sub, G_FILE_TEST_IS_DIR));
  g_assert_cmpuint (count_entries (sub), ==, 0);

  /* A missing file to load is an I/O error naming it. */
  g_autoptr (PlScene) none = pl_scene_load (missing, catalog, &error);
  g_assert_null (none);
  g_assert_error (error, PL_SCENE_ERROR, PL_SCENE_ERROR_IO);
  g_assert_true (g_str_has_prefix (error->message, missing));

  g_clear_error (&error);
  /* A directory is not a scene file. */
  g_assert_null (pl_scene_load (sub, catalog, &error));
  g_assert_error (error, PL_SCENE_ERROR, PL_SCENE_ERROR_IO);
  g_clear_error (&error);

  /* A file over the size limit is refused from its size, before it is read
   * (a sparse file, so the test writes almost nothing). */
  g_autofree char *huge = g_build_filename (dir, "huge.json", NULL);
  FILE *f = fopen (huge, "w");
  g_assert_nonnull (f);
  g_assert_cmpint (ftruncate (fileno (f), (off_t) 300 << 20), ==, 0);
  fclose (f);
  g_assert_null (pl_scene_load (huge, catalog, &error));
  g_assert_error (error, PL_SCENE_ERROR, PL_SCENE_ERROR_PARSE);
  g_autofree char *expect = g_strdup_printf ("%s:1:1: file is too large (314572800 bytes, at most 268435456)", huge);
  g_assert_cmpstr (error->message, ==, expect);
  g_clear_error (&error);
  g_assert_null (pl_path_load (huge, &error));
  g_assert_error (error, PL_SCENE_ERROR, PL_SCENE_ERROR_PARSE);

  g_remove (huge);
  g_rmdir (sub);
  g_remove (file);
  g_rmdir (dir);
}

/* Every error must be a PL_SCENE_ERROR reading "NAME:LINE:COLUMN: message"
 * with the position inside the text. Returns the message after the position. */
static const char *
assert_located_error (const GError *error, const char *name, const char *text, gsize len)
{
  g_assert_nonnull (error);
  g_assert_true (error->domain == PL_SCENE_ERROR);
  g_assert_true (g_str_has_prefix (error->message, name));
  const char *p = error->message + strlen (name);
  g_assert_cmpint (*p, ==, ':');
  char *end;
  guint64 line = g_ascii_strtoull (p + 1, &end, 10);
  g_assert_true (end > p + 1 && *end == ':');
  guint64 column = g_ascii_strtoull (end + 1, &end, 10);
  g_assert_true (*end == ':' && end[1] == ' ');
  guint lines = 1;
  for (gsize i = 0; i < len; i++)
    lines += text[i] == '\n';
  g_assert_cmpuint (line, >=, 1);
  g_assert_cmpuint (line, <=, lines);
  g_assert_cmpuint (column, >=, 1);
  g_assert_cmpuint (column, <=, len + 1);
  return end + 2;
}

static void
test_truncated (void)
{
  gsize len;
  g_autofree char *good = read_fixture ("good.json", &len);
  const char *last = strrchr (good, '}');
  g_assert_nonnull (last);
  gsize whole = (gsize) (last - good) + 1;
  /* Every proper prefix of the root object is refused. */
  for (gsize cut = 0; cut < whole; cut++)
    {
      g_autoptr (GError) error = NULL;
      char *copy = g_memdup2 (good, cut);   /* exact-size copy: no NUL to lean on */
      PlScene *s = pl_scene_load_from_data (copy, cut, "cut.json", catalog, &error);
      g_assert_null (s);
      const char *msg = assert_located_error (error, "cut.json", copy, cut);
      g_assert_true (error->code == PL_SCENE_ERROR_PARSE);
      /* Cut after a whole token, the file can only be incomplete; cut inside
       * a number or a literal ("1e-", "tr") the text may also be wrong there. */
      if (cut > 0 && strchr (",:[{\n ", good[cut - 1]) != NULL)
        g_assert_true (g_str_has_prefix (msg, "unexpected end of the file") || g_str_has_prefix (msg, "empty file"));
      g_free (copy);
    }
  /* Cut inside a string: named as a truncation at the very end. */
  g_autoptr (GError) error = NULL;
  gsize cut = (gsize) (strstr (good, "corridor") - good) + 3;
  g_assert_null (pl_scene_load_from_data (good, cut, "cut.json", catalog, &error));
  g_assert_nonnull (strstr (error->message, "unexpected end of the file"));
  guint line, column;
  pl_json_line_column (good, cut, cut, &line, &column);
  g_autofree char *where = g_strdup_printf ("cut.json:%u:%u: ", line, column);
  g_assert_true (g_str_has_prefix (error->message, where));
}

typedef struct {
  const char *find;      /* unique text in good.json */
  const char *replace;
  PlSceneError code;
  const char *message;   /* expected message after "FILE:L:C: " (prefix) */
} Mutation;

/* Wrong types for every kind of field, and bad numbers. */
static const Mutation mutations[] = {
  { "\"version\": 1", "\"version\": \"1\"", PL_SCENE_ERROR_FORMAT, "version: expected an integer, found a string" },
  { "\"version\": 1", "\"version\": 2", PL_SCENE_ERROR_FORMAT, "version: unsupported version 2" },
  { "\"format\": \"portolan-scene\"", "\"format\": 7", PL_SCENE_ERROR_FORMAT, "format: expected the string \"portolan-scene\", found a number" },
  { "\"name\": \"sample: two storeys\"", "\"name\": 5", PL_SCENE_ERROR_FIELD, "name: expected a string, found a number" },
  { "\"storeys\": [\n    {\"name\": \"ground\", \"elevation\": 0, \"height\": 3},\n    {\"name\": \"first \\\"upper\\\"\", \"elevation\": 3.2, \"height\": 3}\n  ]",
    "\"storeys\": {\"ground\": 0}", PL_SCENE_ERROR_FIELD, "storeys: expected an array, found an object" },
  { "{\"name\": \"ground\", \"elevation\": 0, \"height\": 3}", "[\"ground\", 0, 3]", PL_SCENE_ERROR_FIELD, "storeys[0]: expected an object, found an array" },
  { "\"elevation\": 3.2", "\"elevation\": \"3.2\"", PL_SCENE_ERROR_FIELD, "storeys[1].elevation: expected a number, found a string" },
  { "\"elevation\": 3.2", "\"elevation\": null", PL_SCENE_ERROR_FIELD, "storeys[1].elevation: expected a number, found null" },
  { "\"elevation\": 3.2", "\"elevation\": true", PL_SCENE_ERROR_FIELD, "storeys[1].elevation: expected a number, found a boolean" },
  { "\"elevation\": 3.2", "\"elevation\": [3.2]", PL_SCENE_ERROR_FIELD, "storeys[1].elevation: expected a number, found an array" },
  { "\"elevation\": 3.2", "\"elevation\": 1e999", PL_SCENE_ERROR_FIELD, "storeys[1].elevation: number is out of range (it overflows to infinity)" },
  { "\"elevation\": 3.2", "\"elevation\": -1e999", PL_SCENE_ERROR_FIELD, "storeys[1].elevation: number is out of range (it overflows to infinity)" },
  { "\"elevation\": 3.2", "\"elevation\": 1e308", PL_SCENE_ERROR_FIELD, "storeys[1].elevation: number 1e+308 is out of range" },
  { "\"elevation\": 3.2", "\"elevation\": 10000001", PL_SCENE_ERROR_FIELD, "storeys[1].elevation: number 10000001 is out of range" },
  { "\"elevation\": 3.2", "\"elevation\": 123456789012345678901234567890123456789012345678901234567890", PL_SCENE_ERROR_FIELD, "storeys[1].elevation: number" },
  { "\"elevation\": 3.2, \"height\": 3", "\"elevation\": 3.2, \"height\": 20000", PL_SCENE_ERROR_FIELD, "storeys[1].height: storey height 20000 is not finite or larger than 10000 m" },
  { "\"storey\": 1, \"a\": [6, 0]", "\"storey\": -1, \"a\": [6, 0]", PL_SCENE_ERROR_FIELD, "walls[3].storey: expected a non-negative integer, found -1" },
  { "\"storey\": 1, \"a\": [6, 0]", "\"storey\": 0.5, \"a\": [6, 0]", PL_SCENE_ERROR_FIELD, "walls[3].storey: expected a non-negative integer, found 0.5" },
  { "\"storey\": 1, \"a\": [6, 0]", "\"storey\": 1e300, \"a\": [6, 0]", PL_SCENE_ERROR_FIELD, "walls[3].storey: expected a non-negative integer, found 1e+300" },
  { "\"storey\": 1, \"a\": [6, 0]", "\"storey\": \"1\", \"a\": [6, 0]", PL_SCENE_ERROR_FIELD, "walls[3].storey: expected a non-negative integer, found a string" },
  { "\"storey\": 1, \"a\": [6, 0]", "\"storey\": 7, \"a\": [6, 0]", PL_SCENE_ERROR_REFERENCE, "walls[3].storey: storey 7 does not exist (the scene has 2)" },
  { "\"a\": [0, 0], \"b\": [4, 0]", "\"a\": [0], \"b\": [4, 0]", PL_SCENE_ERROR_FIELD, "walls[1].a: expected an array of 2 numbers [x, y], found an array of another length" },
  { "\"a\": [0, 0], \"b\": [4, 0]", "\"a\": [0, 0, 0], \"b\": [4, 0]", PL_SCENE_ERROR_FIELD, "walls[1].a: expected an array of 2 numbers" },
  { "\"a\": [0, 0], \"b\": [4, 0]", "\"a\": {\"x\": 0}, \"b\": [4, 0]", PL_SCENE_ERROR_FIELD, "walls[1].a: expected an array of 2 numbers [x, y], found an object" },
  { "\"a\": [0, 0], \"b\": [4, 0]", "\"a\": [0, \"0\"], \"b\": [4, 0]", PL_SCENE_ERROR_FIELD, "walls[1].a[1]: expected a number, found a string" },
  { "\"a\": [0, 0], \"b\": [4, 0]", "\"a\": [0, 1e999], \"b\": [4, 0]", PL_SCENE_ERROR_FIELD, "walls[1].a[1]: number is out of range" },
  { "\"a\": [0, 0], \"b\": [4, 0]", "\"a\": [-2e7, 0], \"b\": [4, 0]", PL_SCENE_ERROR_FIELD, "walls[1].a[0]: number -20000000 is out of range" },
  { "\"thickness\": 0.25", "\"thickness\": 0.25, \"thickness\": 0.25", PL_SCENE_ERROR_FIELD, "walls[1].thickness: field appears twice" },
  { "\"thickness\": 0.25", "\"thicknes\": 0.25", PL_SCENE_ERROR_FIELD, "walls[1].thicknes: unknown field" },
  { "\"thickness\": 0.25", "\"thick ness\": 0.25", PL_SCENE_ERROR_FIELD, "walls[1]: unknown field \"thick ness\"" },
  { "\"kind\": \"window\", \"wall\": 1", "\"kind\": \"skylight\", \"wall\": 1", PL_SCENE_ERROR_FIELD, "openings[1].kind: unknown opening kind \"skylight\" (expected door or window)" },
  { "\"kind\": \"window\", \"wall\": 1", "\"kind\": 1, \"wall\": 1", PL_SCENE_ERROR_FIELD, "openings[1].kind: expected a string, found a number" },
  { "\"kind\": \"window\", \"wall\": 1", "\"wall\": 1", PL_SCENE_ERROR_FIELD, "openings[1].kind: missing field" },
  { "\"open\": true, \"hinge\": \"start\", \"swing\": 1}", "\"open\": 1, \"hinge\": \"start\", \"swing\": 1}", PL_SCENE_ERROR_FIELD, "openings[0].open: expected true or false, found a number" },
  { "\"hinge\": \"end\"", "\"hinge\": \"middle\"", PL_SCENE_ERROR_FIELD, "openings[2].hinge: unknown hinge \"middle\" (expected start or end)" },
  { "\"hinge\": \"end\", \"swing\": -1", "\"hinge\": \"end\", \"swing\": 0", PL_SCENE_ERROR_FIELD, "openings[2].swing: swing must be 1 or -1 (found 0)" },
  { "\"kind\": \"corridor\"", "\"kind\": \"attic\"", PL_SCENE_ERROR_FIELD, "cells[1].kind: unknown cell kind \"attic\" (expected room, corridor, open-area or stairwell)" },
  { "\"polygon\": [[4, 0], [6, 0], [6, 6], [4, 6]]", "\"polygon\": [[4, 0], [6, 0], [6, 6], 4]", PL_SCENE_ERROR_FIELD, "cells[1].polygon[3]: expected an array of 2 numbers [x, y], found a number" },
  { "\"polygon\": [[4, 0], [6, 0], [6, 6], [4, 6]]", "\"polygon\": \"square\"", PL_SCENE_ERROR_FIELD, "cells[1].polygon: expected an array, found a string" },
  { "\"cells\": [1, 3]", "\"cells\": [1]", PL_SCENE_ERROR_FIELD, "portals[2].cells: expected an array of 2 cell indices, found an array of another length" },
  { "\"cells\": [1, 3]", "\"cells\": [1, \"3\"]", PL_SCENE_ERROR_FIELD, "portals[2].cells[1]: expected a non-negative integer, found a string" },
  { "\"cells\": [1, 3]", "\"cells\": 13", PL_SCENE_ERROR_FIELD, "portals[2].cells: expected an array of 2 cell indices, found a number" },
  { "\"opening\": 2}", "\"opening\": \"2\"}", PL_SCENE_ERROR_FIELD, "portals[2].opening: expected a non-negative integer, found a string" },
  { "\"opening\": 2}", "\"opening\": 3000000000}", PL_SCENE_ERROR_FIELD, "portals[2].opening: opening index 3000000000 is out of range" },
  { "\"kind\": \"open\"", "\"kind\": \"portal\"", PL_SCENE_ERROR_FIELD, "portals[3].kind: unknown portal kind \"portal\" (expected open, door, window or stair)" },
  { "{\"type\": \"desk\", \"storey\": 1", "{\"type\": \"throne\", \"storey\": 1", PL_SCENE_ERROR_REFERENCE, "objects[2].type: unknown furniture type \"throne\"" },
  { "{\"type\": \"desk\", \"storey\": 1", "{\"type\": [\"desk\"], \"storey\": 1", PL_SCENE_ERROR_FIELD, "objects[2].type: expected a string, found an array" },
  { "{\"type\": \"desk\", \"storey\": 1", "{\"storey\": 1", PL_SCENE_ERROR_FIELD, "objects[2].type: missing field" },
  { "\"scale\": [0.9, 1, 1]", "\"scale\": [0.9, 1]", PL_SCENE_ERROR_FIELD, "objects[2].scale: expected an array of 3 numbers [x, y, z], found an array of another length" },
  { "\"color\": [1, 0.9, 0.8]", "\"color\": \"white\"", PL_SCENE_ERROR_FIELD, "lights[0].color: expected an array of 3 numbers [x, y, z], found a string" },
  { "\"intensity\": 0.8", "\"intensity\": false", PL_SCENE_ERROR_FIELD, "lights[0].intensity: expected a number, found a boolean" },
  { "\"frames\": 120", "\"frames\": 12.5", PL_SCENE_ERROR_FIELD, "paths[0].frames: expected a non-negative integer, found 12.5" },
  { "{\"t\": 0, \"eye\": [1, 1, 1.6], \"yaw\": -0, \"pitch\": 0}", "[0, [1, 1, 1.6]]", PL_SCENE_ERROR_FIELD, "paths[0].keys[0]: expected an object, found an array" },
  { "{\"t\": 2.5,", "{\"t\": \"2.5\",", PL_SCENE_ERROR_FIELD, "paths[0].keys[1].t: expected a number, found a string" },
  { "\"eye\": [5, 2, 1.6]", "\"eye\": [5, 2, null]", PL_SCENE_ERROR_FIELD, "paths[0].keys[1].eye[2]: expected a number, found null" },
  { "\"name\": \"tour\"", "\"name\": \"tour\\ud800\"", PL_SCENE_ERROR_PARSE, "unpaired UTF-16 surrogate in a string" },
  { "\"name\": \"tour\"", "\"name\": \"to\xff\xfeur\"", PL_SCENE_ERROR_FIELD, "paths[0].name: string is not valid UTF-8" },
  { "\n}", "\n} x", PL_SCENE_ERROR_PARSE, "unexpected data after the JSON value" },
  { "\"lights\": [", "\"lamps\": [], \"lights\": [", PL_SCENE_ERROR_FIELD, "lamps: unknown field" },
};

static char *
mutate (const char *good, const Mutation *m)
{
  const char *at = strstr (good, m->find);
  g_assert_nonnull (at);
  g_assert_null (strstr (at + 1, m->find));    /* unique, so the mutation is unambiguous */
  GString *s = g_string_new_len (good, at - good);
  g_string_append (s, m->replace);
  g_string_append (s, at + strlen (m->find));
  return g_string_free (s, FALSE);
}

static void
test_wrong_types (void)
{
  gsize len;
  g_autofree char *good = read_fixture ("good.json", &len);
  for (guint i = 0; i < G_N_ELEMENTS (mutations); i++)
    {
      const Mutation *m = &mutations[i];
      g_autofree char *text = mutate (good, m);
      g_autoptr (GError) error = NULL;
      PlScene *s = pl_scene_load_from_data (text, strlen (text), "m.json", catalog, &error);
      g_test_message ("mutation %u: %s", i, error ? error->message : "(loaded)");
      g_assert_null (s);
      const char *msg = assert_located_error (error, "m.json", text, strlen (text));
      g_assert_true (g_str_has_prefix (msg, m->message));
      g_assert_cmpint (error->code, ==, m->code);
      /* The position is that of the named value (or of its object when it is missing). */
      gsize plen = pl_json_path_prefix (msg);
      if (plen > 0)
        {
          g_autofree char *path = g_strndup (msg, plen);
          guint line, column;
          pl_json_line_column (text, strlen (text), pl_json_locate (text, strlen (text), path), &line, &column);
          g_autofree char *where = g_strdup_printf ("m.json:%u:%u: ", line, column);
          g_assert_true (g_str_has_prefix (error->message, where));
        }
    }
}

static void
test_deep_nesting (void)
{
  const guint depth = 10000;
  GString *s = g_string_new (NULL);
  for (guint i = 0; i < depth; i++)
    g_string_append_c (s, '[');
  for (guint i = 0; i < depth; i++)
    g_string_append_c (s, ']');
  g_autoptr (GError) error = NULL;
  g_assert_null (pl_scene_load_from_data (s->str, s->len, "deep.json", catalog, &error));
  g_assert_error (error, PL_SCENE_ERROR, PL_SCENE_ERROR_PARSE);
  g_assert_cmpstr (error->message, ==, "deep.json:1:65: nesting deeper than 64 levels");
  g_clear_error (&error);
  g_assert_null (pl_path_load_from_data (s->str, s->len, "deep.json", &error));
  g_assert_error (error, PL_SCENE_ERROR, PL_SCENE_ERROR_PARSE);
  g_clear_error (&error);

  /* Inside a field, over two lines; brackets in strings do not count. */
  g_string_assign (s, "{\"format\": \"portolan-scene\", \"version\": 1, \"name\": \"[[[[\",\n \"storeys\": ");
  for (guint i = 0; i < depth; i++)
    g_string_append (s, "{\"a\":");
  g_assert_null (pl_scene_load_from_data (s->str, s->len, "deep.json", catalog, &error));
  g_assert_cmpstr (error->message, ==, "deep.json:2:328: nesting deeper than 64 levels");
  g_clear_error (&error);

  /* Exactly at the limit the parser runs and the reader names the type error. */
  g_string_assign (s, "{\"format\": \"portolan-scene\", \"version\": 1, \"name\": ");
  for (guint i = 0; i < PL_JSON_MAX_DEPTH - 1; i++)
    g_string_append_c (s, '[');
  for (guint i = 0; i < PL_JSON_MAX_DEPTH - 1; i++)
    g_string_append_c (s, ']');
  g_string_append_c (s, '}');
  g_assert_null (pl_scene_load_from_data (s->str, s->len, "deep.json", catalog, &error));
  g_assert_cmpstr (error->message, ==, "deep.json:1:52: name: expected a string, found an array");
  g_string_free (s, TRUE);
}

typedef struct {
  const char *text;
  const char *message;  /* the whole expected message */
} Corrupt;

static void
test_small_corrupt (void)
{
  static const Corrupt cases[] = {
    { "", "c.json:1:1: empty file (expected a JSON object)" },
    { "  \n\t ", "c.json:2:3: empty file (expected a JSON object)" },
    { "null", "c.json:1:1: expected a JSON object at the top level, found null" },
    { "[]", "c.json:1:1: expected a JSON object at the top level, found an array" },
    { "\"portolan-scene\"", "c.json:1:1: expected a JSON object at the top level, found a string" },
    { "{}", "c.json:1:1: format: missing field (not a portolan-scene file)" },
    { "{\"format\": \"portolan-scene\"}", "c.json:1:1: version: missing field" },
    { "{\"format\": \"portolan-scene\", \"version\": 1}x", "c.json:1:43: unexpected data after the JSON value" },
    { "{\"format\": \"portolan-scene\",\n \"version\": 1,,}", "c.json:2:15: expected a field name in double quotes" },
    { "{\"format\": \"portolan-scene\", \"version\": 1", "c.json:1:42: unexpected end of the file (truncated, or a bracket is not closed)" },
    { "{\"format\": \"portolan-scene\", \"version\": nan}", "c.json:1:41: expected a value (object, array, string, number, true, false or null)" },
    { "{\"format\": \"portolan-scene\", \"version\": 1, \"storeys\": [{\"elevation\": 0}]}", "c.json:1:56: storeys[0].height: missing field" },
    { "{\"format\": \"portolan-scene\", \"version\": 1, \"paths\": [{\"fov\": 1, \"frames\": 1, \"keys\": {}}]}",
      "c.json:1:86: paths[0].keys: expected an array, found an object" },
    { "\xef\xbb\xbf{\"format\": \"portolan-scene\", \"version\": 1, \"walls\": 3}", "c.json:1:53: walls: expected an array, found a number" },
  };
  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    {
      g_autoptr (GError) error = NULL;
      PlScene *s = pl_scene_load_from_data (cases[i].text, strlen (cases[i].text), "c.json", catalog, &error);
      g_assert_null (s);
      g_assert_cmpstr (error->message, ==, cases[i].message);
    }
  /* A NUL byte is refused where it is, even with valid JSON around it. */
  const char nul[] = "{\"format\": \"portolan-scene\",\0 \"version\": 1}";
  g_autoptr (GError) error = NULL;
  g_assert_null (pl_scene_load_from_data (nul, sizeof nul - 1, "c.json", catalog, &error));
  g_assert_cmpstr (error->message, ==, "c.json:1:29: NUL byte in the file (not a JSON text)");
  g_clear_error (&error);

  /* The smallest valid scene, with every section left out. */
  const char *empty = "{\"format\": \"portolan-scene\", \"version\": 1}";
  g_autoptr (PlScene) s = pl_scene_load_from_data (empty, strlen (empty), "c.json", catalog, &error);
  g_assert_no_error (error);
  g_assert_cmpuint (s->cells.n, ==, 0);
  g_assert_cmpstr (s->name, ==, "");
}

/* Optional fields take their documented defaults. */
static void
test_defaults (void)
{
  const char *text =
    "{\"format\": \"portolan-scene\", \"version\": 1,\n"
    " \"storeys\": [{\"elevation\": 0, \"height\": 3}],\n"
    " \"walls\": [{\"storey\": 0, \"a\": [0, 0], \"b\": [4, 0], \"thickness\": 0.1, \"height\": 3}],\n"
    " \"openings\": [{\"kind\": \"door\", \"wall\": 0, \"offset\": 1, \"width\": 1, \"head\": 2}],\n"
    " \"cells\": [{\"storey\": 0, \"polygon\": [[0, 0], [4, 0], [4, 3], [0, 3]]},\n"
    "           {\"storey\": 0, \"polygon\": [[0, -3], [4, -3], [4, 0], [0, 0]]},\n"
    "           {\"storey\": 0, \"polygon\": [[4, 0], [8, 0], [8, 3], [4, 3]]}],\n"
    " \"portals\": [{\"kind\": \"door\", \"cells\": [0, 1], \"a\": [1, 0], \"b\": [2, 0], \"opening\": 0},\n"
    "             {\"kind\": \"open\", \"cells\": [0, 2], \"a\": [4, 0], \"b\": [4, 3]}],\n"
    " \"objects\": [{\"type\": \"desk\", \"storey\": 0, \"position\": [2, 2, 0]}],\n"
    " \"lights\": [{\"storey\": 0, \"position\": [2, 2, 2.5]}],\n"
    " \"paths\": [{\"fov\": 1, \"frames\": 1, \"keys\": [{\"t\": 0, \"eye\": [1, 1, 1.5]}]}]}\n";
  g_autoptr (GError) error = NULL;
  g_autoptr (PlScene) s = pl_scene_load_from_data (text, strlen (text), "d.json", catalog, &error);
  g_assert_no_error (error);
  g_assert_cmpstr (s->storeys.v[0].name, ==, "");
  const PlOpening *op = &s->openings.v[0];
  g_assert_cmpfloat (op->sill, ==, 0);
  g_assert_false (op->open);
  g_assert_cmpint (op->hinge, ==, PL_HINGE_START);
  g_assert_cmpint (op->swing, ==, 1);
  g_assert_cmpint (s->cells.v[0].kind, ==, PL_CELL_ROOM);
  g_assert_cmpint (s->portals.v[1].opening, ==, -1);
  g_assert_cmpfloat (s->objects.v[0].yaw, ==, 0);
  g_assert_cmpfloat (s->objects.v[0].scale.x, ==, 1);
  g_assert_cmpfloat (s->objects.v[0].scale.z, ==, 1);
  g_assert_cmpfloat (s->lights.v[0].color[1], ==, 1);
  g_assert_cmpfloat (s->lights.v[0].intensity, ==, 1);
  g_assert_cmpfloat (s->paths.v[0]->keys.v[0].yaw, ==, 0);
  g_assert_cmpfloat (s->paths.v[0]->keys.v[0].pitch, ==, 0);
  g_assert_cmpstr (s->paths.v[0]->name, ==, "");
}

/* Random bytes, and random byte edits of a good file: any outcome but a crash
 * is allowed, an error must be located, and whatever loads must round-trip. */
static void
test_garbage (void)
{
  gsize len;
  g_autofree char *good = read_fixture ("good.json", &len);
  g_autoptr (GRand) rand = g_rand_new_with_seed (20240601);
  static const char alphabet[] = "{}[],:\"\\ 0123456789.-+eEtruefalsn";
  guint loaded = 0;
  for (guint round = 0; round < 1500; round++)
    {
      gsize n;
      char *text;
      if (round < 300)
        {
          n = g_rand_int_range (rand, 1, 400);
          text = g_malloc (n);
          for (gsize i = 0; i < n; i++)
            text[i] = round < 150 ? (char) g_rand_int_range (rand, 0, 256)
                                  : alphabet[g_rand_int_range (rand, 0, sizeof alphabet - 1)];
        }
      else
        {
          n = len;
          text = g_memdup2 (good, len);
          guint edits = g_rand_int_range (rand, 1, 4);
          for (guint e = 0; e < edits; e++)
            text[g_rand_int_range (rand, 0, (gint32) n)] = alphabet[g_rand_int_range (rand, 0, sizeof alphabet - 1)];
        }
      g_autoptr (GError) error = NULL;
      g_autoptr (PlScene) s = pl_scene_load_from_data (text, n, "g.json", catalog, &error);
      if (s == NULL)
        assert_located_error (error, "g.json", text, n);
      else
        {
          gsize l1, l2;
          g_autofree char *d1 = pl_scene_to_data (s, &l1);
          g_autoptr (PlScene) s2 = pl_scene_load_from_data (d1, l1, "g2.json", catalog, &error);
          g_assert_no_error (error);
          assert_scenes_equal (s, s2);
          g_autofree char *d2 = pl_scene_to_data (s2, &l2);
          g_assert_cmpmem (d1, l1, d2, l2);
          loaded++;
        }
      g_free (text);
    }
  /* Some edits (a digit for a digit) keep the file valid: the round-trip branch ran. */
  g_assert_cmpuint (loaded, >, 0);
}

typedef struct {
  const char *text;
  const char *path;
  const char *at;       /* the text the offset must point at */
} LocateCase;

static void
test_locate (void)
{
  static const LocateCase cases[] = {
    { "{\"a\": 1, \"b\": [10, 20, {\"c\": \"x\"}]}", "b[2].c", "\"x\"}" },
    { "{\"a\": 1, \"b\": [10, 20, {\"c\": \"x\"}]}", "b[1]", "20," },
    { "{\"a\": 1, \"b\": [10, 20, {\"c\": \"x\"}]}", "b[7]", "[10" },              /* no such element: the array */
    { "{\"a\": 1, \"b\": [10, 20, {\"c\": \"x\"}]}", "b[2].d", "{\"c\"" },         /* no such member: the object */
    { "{\"a\": 1, \"b\": [10, 20, {\"c\": \"x\"}]}", "", "{\"a\"" },
    { "{\"a]\": \"}\", \"a\": [\"[\", {\"a\\\"\": 0, \"a\": 2}]}", "a[1].a", "2}" },   /* brackets and quotes in strings */
    { "{\"\\u0062\": 1, \"b\\/\": 2, \"b\": 3}", "b", "1," },                      /* escaped key */
    { "\xef\xbb\xbf {\"k\": [[1, 2], [3, 4]]}", "k[1][0]", "3," },
    { "{\"k\": [[1, 2], [3, 4]]}", "k[1].x", "[3" },
    { "{\"k\":\n\t[ ]}", "k[0]", "[ ]" },
  };
  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    {
      const LocateCase *c = &cases[i];
      gsize off = pl_json_locate (c->text, strlen (c->text), c->path);
      g_assert_true (g_str_has_prefix (c->text + off, c->at));
    }
  /* Columns count characters, not bytes; lines count newlines. */
  const char *t = "{\n  \"n\": \"\xc3\xbc\xc3\xbc\", \"x\": 1}";
  guint line, column;
  pl_json_line_column (t, strlen (t), pl_json_locate (t, strlen (t), "x"), &line, &column);
  g_assert_cmpuint (line, ==, 2);
  g_assert_cmpuint (column, ==, 19);
  g_assert_cmpuint (pl_json_path_prefix ("cells[3].polygon: cell is not convex"), ==, 16);
  g_assert_cmpuint (pl_json_path_prefix ("no path here"), ==, 0);
  g_assert_cmpuint (pl_json_path_prefix ("name: x"), ==, 4);
  /* Truncated text never makes the locator read past the end. */
  const char *cut = "{\"a\": [1, {\"b\": \"unterminated";
  for (gsize n = 0; n <= strlen (cut); n++)
    g_assert_cmpuint (pl_json_locate (cut, n, "a[1].b"), <=, n);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  catalog = pl_catalog_new ();
  g_test_add_func ("/scene/io/round-trip", test_round_trip);
  g_test_add_func ("/scene/io/fixture-canonical", test_fixture_canonical);
  g_test_add_func ("/scene/io/numbers-exact", test_numbers_exact);
  g_test_add_func ("/scene/io/non-finite-save", test_non_finite_save);
  g_test_add_func ("/scene/io/path-file", test_path_file);
  g_test_add_func ("/scene/io/atomic-save", test_atomic_save);
  g_test_add_func ("/scene/io/defaults", test_defaults);
  g_test_add_func ("/scene/io/locate", test_locate);
  g_test_add_func ("/scene/io/corrupt/truncated", test_truncated);
  g_test_add_func ("/scene/io/corrupt/wrong-types", test_wrong_types);
  g_test_add_func ("/scene/io/corrupt/deep-nesting", test_deep_nesting);
  g_test_add_func ("/scene/io/corrupt/small", test_small_corrupt);
  g_test_add_func ("/scene/io/corrupt/garbage", test_garbage);
  int ret = g_test_run ();
  pl_catalog_unref (catalog);
  return ret;
}
