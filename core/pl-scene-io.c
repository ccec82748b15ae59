/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-scene-io.c: loading scene and path files (docs/scene-format.md).
 *
 * The text goes through four gates, each refusing the whole file: size and
 * NUL bytes, nesting depth (before cJSON recurses), cJSON's parser, then a
 * typed reader that builds a fresh PlScene field by field, followed by
 * pl_scene_finish() and pl_scene_validate(). Every message is first written
 * as "JSON.PATH: what is wrong"; one function then turns the path into
 * "FILE:LINE:COLUMN: " by re-scanning the text (pl-json-locate.h). Writing
 * lives in pl-scene-write.c. */
#define G_LOG_DOMAIN "pl-scene-io"
#include "config.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cjson/cJSON.h>
#include <glib/gstdio.h>

#include "pl-scene-io.h"
#include "pl-catalog.h"
#include "pl-json-locate.h"

/* Largest file the loaders read: cJSON needs about ten times the text in nodes. */
#define MAX_FILE_SIZE ((gsize) 256 << 20)

typedef struct {
  char       path[256];   /* JSON path of the value being read */
  gsize      plen;
  GError    *error;       /* "PATH: message", no position yet */
} Reader;

static gsize
path_push (Reader *r, const char *field)
{
  gsize old = r->plen;
  if (field != NULL)
    r->plen += g_snprintf (r->path + r->plen, sizeof r->path - r->plen, "%s%s", r->plen ? "." : "", field);
  r->plen = MIN (r->plen, sizeof r->path - 1);
  return old;
}

static gsize
path_push_index (Reader *r, guint index)
{
  gsize old = r->plen;
  r->plen += g_snprintf (r->path + r->plen, sizeof r->path - r->plen, "[%u]", index);
  r->plen = MIN (r->plen, sizeof r->path - 1);
  return old;
}

static void
path_pop (Reader *r, gsize old)
{
  r->plen = old;
  r->path[old] = '\0';
}

/* Records the first error, at the current path extended by `field` (may be NULL). */
static gboolean G_GNUC_PRINTF (4, 5)
reader_fail (Reader *r, PlSceneError code, const char *field, const char *format, ...)
{
  if (r->error != NULL)
    return FALSE;
  va_list args;
  va_start (args, format);
  char *msg = g_strdup_vprintf (format, args);
  va_end (args);
  gsize old = path_push (r, field);
  if (r->plen > 0)
    r->error = g_error_new (PL_SCENE_ERROR, code, "%s: %s", r->path, msg);
  else
    r->error = g_error_new_literal (PL_SCENE_ERROR, code, msg);
  path_pop (r, old);
  g_free (msg);
  return FALSE;
}

static const char *
type_name (const cJSON *v)
{
  if (cJSON_IsNull (v))
    return "null";
  if (cJSON_IsBool (v))
    return "a boolean";
  if (cJSON_IsNumber (v))
    return "a number";
  if (cJSON_IsString (v))
    return "a string";
  if (cJSON_IsArray (v))
    return "an array";
  if (cJSON_IsObject (v))
    return "an object";
  return "an invalid value";
}

static gboolean
is_identifier (const char *s)
{
  if (s == NULL || !(g_ascii_isalpha (*s) || *s == '_'))
    return FALSE;
  for (; *s; s++)
    if (!(g_ascii_isalnum (*s) || *s == '_'))
      return FALSE;
  return TRUE;
}

/* Maps the members of `obj` onto slot[] by names[]; unknown and repeated
 * members are errors (a typo must not silently become a default). */
static gboolean
take_fields (Reader *r, const cJSON *obj, const char *const *names, guint n, const cJSON **slot)
{
  if (!cJSON_IsObject (obj))
    return reader_fail (r, PL_SCENE_ERROR_FIELD, NULL, "expected an object, found %s", type_name (obj));
  memset (slot, 0, n * sizeof *slot);
  for (const cJSON *c = obj->child; c != NULL; c = c->next)
    {
      const char *key = c->string ? c->string : "";
      guint k = 0;
      while (k < n && strcmp (names[k], key) != 0)
        k++;
      gboolean plain = is_identifier (key) && strlen (key) < 64;
      if (k == n && plain)
        return reader_fail (r, PL_SCENE_ERROR_FIELD, key, "unknown field");
      if (k == n)
        {
          g_autofree char *esc = g_strescape (key, NULL);
          return reader_fail (r, PL_SCENE_ERROR_FIELD, NULL, "unknown field \"%.64s\"", esc);
        }
      if (slot[k] != NULL)
        return reader_fail (r, PL_SCENE_ERROR_FIELD, key, "field appears twice");
      slot[k] = c;
    }
  return TRUE;
}

static gboolean
missing (Reader *r, const char *field)
{
  return reader_fail (r, PL_SCENE_ERROR_FIELD, field, "missing field");
}

/* Any number: finite and within ±PL_SCENE_MAX_COORD (sizes are narrowed by the validator). */
static gboolean
get_number (Reader *r, const cJSON *v, const char *field, gboolean required, double def, double *out)
{
  if (v == NULL)
    {
      *out = def;
      return !required || missing (r, field);
    }
  if (!cJSON_IsNumber (v))
    return reader_fail (r, PL_SCENE_ERROR_FIELD, field, "expected a number, found %s", type_name (v));
  double d = v->valuedouble;
  if (!isfinite (d))
    return reader_fail (r, PL_SCENE_ERROR_FIELD, field, "number is out of range (it overflows to infinity)");
  if (fabs (d) > PL_SCENE_MAX_COORD)
    return reader_fail (r, PL_SCENE_ERROR_FIELD, field, "number %.15g is out of range (|x| > %.15g)", d, PL_SCENE_MAX_COORD);
  *out = d;
  return TRUE;
}

static gboolean
get_index (Reader *r, const cJSON *v, const char *field, guint *out)
{
  if (v == NULL)
    return missing (r, field);
  if (!cJSON_IsNumber (v))
    return reader_fail (r, PL_SCENE_ERROR_FIELD, field, "expected a non-negative integer, found %s", type_name (v));
  double d = v->valuedouble;
  if (!(d >= 0 && d <= G_MAXUINT32 && d == floor (d)))
    return reader_fail (r, PL_SCENE_ERROR_FIELD, field, "expected a non-negative integer, found %.15g", d);
  *out = (guint) d;
  return TRUE;
}

static gboolean
get_string (Reader *r, const cJSON *v, const char *field, const char *def, char **out)
{
  if (v == NULL)
    {
      *out = g_strdup (def);
      return TRUE;
    }
  if (!cJSON_IsString (v) || v->valuestring == NULL)
    return reader_fail (r, PL_SCENE_ERROR_FIELD, field, "expected a string, found %s", type_name (v));
  if (!g_utf8_validate (v->valuestring, -1, NULL))
    return reader_fail (r, PL_SCENE_ERROR_FIELD, field, "string is not valid UTF-8");
  *out = g_strdup (v->valuestring);
  return TRUE;
}

static gboolean
get_bool (Reader *r, const cJSON *v, const char *field, gboolean def, gboolean *out)
{
  *out = def;
  if (v == NULL)
    return TRUE;
  if (!cJSON_IsBool (v))
    return reader_fail (r, PL_SCENE_ERROR_FIELD, field, "expected true or false, found %s", type_name (v));
  *out = cJSON_IsTrue (v);
  return TRUE;
}

/* A string naming one of names[0..n); `what` names the enumeration in messages. */
static gboolean
get_enum (Reader *r, const cJSON *v, const char *field, const char *const *names, guint n,
          const char *what, int def, int *out)
{
  *out = def;
  if (v == NULL)
    return def >= 0 || missing (r, field);
  if (!cJSON_IsString (v) || v->valuestring == NULL)
    return reader_fail (r, PL_SCENE_ERROR_FIELD, field, "expected a string, found %s", type_name (v));
  for (guint k = 0; k < n; k++)
    if (strcmp (v->valuestring, names[k]) == 0)
      {
        *out = (int) k;
        return TRUE;
      }
  GString *list = g_string_new (NULL);
  for (guint k = 0; k < n; k++)
    g_string_append_printf (list, "%s%s", k == 0 ? "" : k + 1 == n ? " or " : ", ", names[k]);
  g_autofree char *esc = g_strescape (v->valuestring, NULL);
  reader_fail (r, PL_SCENE_ERROR_FIELD, field, "unknown %s \"%.64s\" (expected %s)", what, esc, list->str);
  g_string_free (list, TRUE);
  return FALSE;
}

/* An array of exactly n numbers; a missing field takes def[] when given. */
static gboolean
get_numbers (Reader *r, const cJSON *v, const char *field, guint n, const double *def, double *out)
{
  static const char *const shapes[] = { "", "[x]", "[x, y]", "[x, y, z]" };
  if (v == NULL)
    {
      if (def == NULL)
        return missing (r, field);
      memcpy (out, def, n * sizeof *out);
      return TRUE;
    }
  if (!cJSON_IsArray (v) || cJSON_GetArraySize (v) != (int) n)
    return reader_fail (r, PL_SCENE_ERROR_FIELD, field, "expected an array of %u numbers %s, found %s",
                        n, shapes[MIN (n, 3u)], cJSON_IsArray (v) ? "an array of another length" : type_name (v));
  gsize old = path_push (r, field);
  guint k = 0;
  gboolean ok = TRUE;
  for (const cJSON *c = v->child; c != NULL && ok; c = c->next, k++)
    {
      gsize o2 = path_push_index (r, k);
      ok = get_number (r, c, NULL, TRUE, 0, &out[k]);
      path_pop (r, o2);
    }
  path_pop (r, old);
  return ok;
}

static gboolean
get_vec2 (Reader *r, const cJSON *v, const char *field, PlVec2 *out)
{
  double d[2];
  if (!get_numbers (r, v, field, 2, NULL, d))
    return FALSE;
  *out = pl_vec2 (d[0], d[1]);
  return TRUE;
}

static gboolean
get_vec3 (Reader *r, const cJSON *v, const char *field, const double *def, PlVec3 *out)
{
  double d[3];
  if (!get_numbers (r, v, field, 3, def, d))
    return FALSE;
  *out = pl_vec3 (d[0], d[1], d[2]);
  return TRUE;
}

/* Calls read(r, element, index, data) for each element of an optional array
 * section, with the path extended to "field[i]". */
typedef gboolean (*ReadFunc) (Reader *r, const cJSON *v, gpointer data);

static gboolean
read_array (Reader *r, const cJSON *v, const char *field, gboolean required, ReadFunc read, gpointer data)
{
  if (v == NULL)
    return !required || missing (r, field);
  if (!cJSON_IsArray (v))
    return reader_fail (r, PL_SCENE_ERROR_FIELD, field, "expected an array, found %s", type_name (v));
  gsize old = path_push (r, field);
  guint i = 0;
  gboolean ok = TRUE;
  for (const cJSON *c = v->child; c != NULL && ok; c = c->next, i++)
    {
      gsize o2 = path_push_index (r, i);
      ok = read (r, c, data);
      path_pop (r, o2);
    }
  path_pop (r, old);
  return ok;
}

/* "format" and "version" come first so a foreign file is named as such
 * before its fields are judged. */
static gboolean
check_header (Reader *r, const cJSON *root, const char *format)
{
  if (!cJSON_IsObject (root))
    return reader_fail (r, PL_SCENE_ERROR_FORMAT, NULL, "expected a JSON object at the top level, found %s",
                        type_name (root));
  const cJSON *f = cJSON_GetObjectItemCaseSensitive (root, "format");
  const cJSON *v = cJSON_GetObjectItemCaseSensitive (root, "version");
  if (f == NULL)
    return reader_fail (r, PL_SCENE_ERROR_FORMAT, "format", "missing field (not a %s file)", format);
  if (!cJSON_IsString (f) || f->valuestring == NULL)
    return reader_fail (r, PL_SCENE_ERROR_FORMAT, "format", "expected the string \"%s\", found %s", format, type_name (f));
  if (strcmp (f->valuestring, format) != 0)
    {
      g_autofree char *esc = g_strescape (f->valuestring, NULL);
      return reader_fail (r, PL_SCENE_ERROR_FORMAT, "format", "not a %s file (format is \"%.64s\")", format, esc);
    }
  if (v == NULL)
    return reader_fail (r, PL_SCENE_ERROR_FORMAT, "version", "missing field");
  if (!cJSON_IsNumber (v))
    return reader_fail (r, PL_SCENE_ERROR_FORMAT, "version", "expected an integer, found %s", type_name (v));
  if (v->valuedouble != 1)
    return reader_fail (r, PL_SCENE_ERROR_FORMAT, "version", "unsupported version %.15g (this program reads version 1)",
                        v->valuedouble);
  return TRUE;
}

static const char *const opening_kind_names[] = { "door", "window" };
static const char *const hinge_names[] = { "start", "end" };
static const char *const cell_kind_names[] = { "room", "corridor", "open-area", "stairwell" };
static const char *const portal_kind_names[] = { "open", "door", "window", "stair" };

static gboolean
read_storey (Reader *r, const cJSON *v, gpointer data)
{
  static const char *const names[] = { "name", "elevation", "height" };
  const cJSON *f[G_N_ELEMENTS (names)];
  g_autofree char *name = NULL;
  double elevation, height;
  if (!take_fields (r, v, names, G_N_ELEMENTS (names), f) ||
      !get_string (r, f[0], "name", "", &name) ||
      !get_number (r, f[1], "elevation", TRUE, 0, &elevation) ||
      !get_number (r, f[2], "height", TRUE, 0, &height))
    return FALSE;
  pl_scene_add_storey (data, name, elevation, height);
  return TRUE;
}

static gboolean
read_wall (Reader *r, const cJSON *v, gpointer data)
{
  static const char *const names[] = { "storey", "a", "b", "thickness", "height" };
  const cJSON *f[G_N_ELEMENTS (names)];
  guint storey;
  PlVec2 a, b;
  double thickness, height;
  if (!take_fields (r, v, names, G_N_ELEMENTS (names), f) ||
      !get_index (r, f[0], "storey", &storey) ||
      !get_vec2 (r, f[1], "a", &a) ||
      !get_vec2 (r, f[2], "b", &b) ||
      !get_number (r, f[3], "thickness", TRUE, 0, &thickness) ||
      !get_number (r, f[4], "height", TRUE, 0, &height))
    return FALSE;
  pl_scene_add_wall (data, storey, a, b, thickness, height);
  return TRUE;
}

static gboolean
read_opening (Reader *r, const cJSON *v, gpointer data)
{
  static const char *const names[] = { "kind", "wall", "offset", "width", "sill", "head", "open", "hinge", "swing" };
  const cJSON *f[G_N_ELEMENTS (names)];
  PlOpening op = { 0 };
  int kind, hinge;
  double swing;
  if (!take_fields (r, v, names, G_N_ELEMENTS (names), f) ||
      !get_enum (r, f[0], "kind", opening_kind_names, 2, "opening kind", -1, &kind) ||
      !get_index (r, f[1], "wall", &op.wall) ||
      !get_number (r, f[2], "offset", TRUE, 0, &op.offset) ||
      !get_number (r, f[3], "width", TRUE, 0, &op.width) ||
      !get_number (r, f[4], "sill", FALSE, 0, &op.sill) ||
      !get_number (r, f[5], "head", TRUE, 0, &op.head) ||
      !get_bool (r, f[6], "open", FALSE, &op.open) ||
      !get_enum (r, f[7], "hinge", hinge_names, 2, "hinge", PL_HINGE_START, &hinge) ||
      !get_number (r, f[8], "swing", FALSE, 1, &swing))
    return FALSE;
  if (swing != 1 && swing != -1)
    return reader_fail (r, PL_SCENE_ERROR_FIELD, "swing", "swing must be 1 or -1 (found %.15g)", swing);
  op.kind = (PlOpeningKind) kind;
  op.hinge = (PlHinge) hinge;
  op.swing = (int) swing;
  pl_scene_add_opening (data, &op);
  return TRUE;
}

typedef PL_ARRAY (PlVec2) Vec2Array;

static gboolean
read_vertex (Reader *r, const cJSON *v, gpointer data)
{
  PlVec2 *p = PL_ARRAY_PUSH (*(Vec2Array *) data);
  return get_vec2 (r, v, NULL, p);
}

static gboolean
read_cell (Reader *r, const cJSON *v, gpointer data)
{
  static const char *const names[] = { "name", "kind", "storey", "polygon" };
  const cJSON *f[G_N_ELEMENTS (names)];
  g_autofree char *name = NULL;
  int kind;
  guint storey;
  Vec2Array polygon = { 0 };
  gboolean ok = take_fields (r, v, names, G_N_ELEMENTS (names), f) &&
                get_string (r, f[0], "name", "", &name) &&
                get_enum (r, f[1], "kind", cell_kind_names, G_N_ELEMENTS (cell_kind_names), "cell kind",
                          PL_CELL_ROOM, &kind) &&
                get_index (r, f[2], "storey", &storey) &&
                read_array (r, f[3], "polygon", TRUE, read_vertex, &polygon);
  if (ok)
    pl_scene_add_cell (data, name, (PlCellKind) kind, storey, polygon.v, polygon.n);
  PL_ARRAY_CLEAR (polygon);
  return ok;
}

static gboolean
read_portal (Reader *r, const cJSON *v, gpointer data)
{
  static const char *const names[] = { "kind", "cells", "a", "b", "opening" };
  const cJSON *f[G_N_ELEMENTS (names)];
  int kind;
  guint cell[2];
  PlVec2 a = { 0, 0 }, b = { 0, 0 };
  gint opening = -1;
  if (!take_fields (r, v, names, G_N_ELEMENTS (names), f) ||
      !get_enum (r, f[0], "kind", portal_kind_names, G_N_ELEMENTS (portal_kind_names), "portal kind", -1, &kind))
    return FALSE;
  if (!cJSON_IsArray (f[1]) || cJSON_GetArraySize (f[1]) != 2)
    return f[1] == NULL ? missing (r, "cells")
                        : reader_fail (r, PL_SCENE_ERROR_FIELD, "cells", "expected an array of 2 cell indices, found %s",
                                       cJSON_IsArray (f[1]) ? "an array of another length" : type_name (f[1]));
  gsize old = path_push (r, "cells");
  for (guint k = 0; k < 2; k++)
    {
      gsize o2 = path_push_index (r, k);
      gboolean ok = get_index (r, cJSON_GetArrayItem (f[1], (int) k), NULL, &cell[k]);
      path_pop (r, o2);
      if (!ok)
        {
          path_pop (r, old);
          return FALSE;
        }
    }
  path_pop (r, old);
  /* Stair portals are vertical: their segment is unused and may be left out. */
  gboolean stair = kind == PL_PORTAL_STAIR;
  if ((f[2] != NULL || !stair) && !get_vec2 (r, f[2], "a", &a))
    return FALSE;
  if ((f[3] != NULL || !stair) && !get_vec2 (r, f[3], "b", &b))
    return FALSE;
  if (f[4] != NULL && !cJSON_IsNull (f[4]))
    {
      guint index;
      if (!get_index (r, f[4], "opening", &index))
        return FALSE;
      if (index > G_MAXINT32)
        return reader_fail (r, PL_SCENE_ERROR_FIELD, "opening", "opening index %u is out of range", index);
      opening = (gint) index;
    }
  pl_scene_add_portal (data, (PlPortalKind) kind, cell[0], cell[1], a, b, opening);
  return TRUE;
}

static gboolean
read_object (Reader *r, const cJSON *v, gpointer data)
{
  static const char *const names[] = { "type", "storey", "position", "yaw", "scale" };
  static const double unit[3] = { 1, 1, 1 };
  const cJSON *f[G_N_ELEMENTS (names)];
  PlScene *s = data;
  g_autofree char *type_name_str = NULL;
  guint type, storey;
  PlVec3 position, scale;
  double yaw;
  if (!take_fields (r, v, names, G_N_ELEMENTS (names), f))
    return FALSE;
  if (f[0] == NULL)
    return missing (r, "type");
  if (!get_string (r, f[0], "type", "", &type_name_str))
    return FALSE;
  if (!pl_catalog_lookup (s->catalog, type_name_str, &type))
    {
      g_autofree char *esc = g_strescape (type_name_str, NULL);
      return reader_fail (r, PL_SCENE_ERROR_REFERENCE, "type", "unknown furniture type \"%.64s\"", esc);
    }
  if (!get_index (r, f[1], "storey", &storey) ||
      !get_vec3 (r, f[2], "position", NULL, &position) ||
      !get_number (r, f[3], "yaw", FALSE, 0, &yaw) ||
      !get_vec3 (r, f[4], "scale", unit, &scale))
    return FALSE;
  pl_scene_add_object (s, type, storey, position, yaw, scale);
  return TRUE;
}

static gboolean
read_light (Reader *r, const cJSON *v, gpointer data)
{
  static const char *const names[] = { "storey", "position", "color", "intensity" };
  static const double white[3] = { 1, 1, 1 };
  const cJSON *f[G_N_ELEMENTS (names)];
  PlScene *s = data;
  guint storey;
  PlVec3 position, color;
  double intensity;
  if (!take_fields (r, v, names, G_N_ELEMENTS (names), f) ||
      !get_index (r, f[0], "storey", &storey) ||
      !get_vec3 (r, f[1], "position", NULL, &position) ||
      !get_vec3 (r, f[2], "color", white, &color) ||
      !get_number (r, f[3], "intensity", FALSE, 1, &intensity))
    return FALSE;
  guint index = pl_scene_add_light (s, storey, position, intensity);
  PlLight *l = &s->lights.v[index];
  l->color[0] = color.x;
  l->color[1] = color.y;
  l->color[2] = color.z;
  return TRUE;
}

static gboolean
read_key (Reader *r, const cJSON *v, gpointer data)
{
  static const char *const names[] = { "t", "eye", "yaw", "pitch" };
  const cJSON *f[G_N_ELEMENTS (names)];
  double t, yaw, pitch;
  PlVec3 eye;
  if (!take_fields (r, v, names, G_N_ELEMENTS (names), f) ||
      !get_number (r, f[0], "t", TRUE, 0, &t) ||
      !get_vec3 (r, f[1], "eye", NULL, &eye) ||
      !get_number (r, f[2], "yaw", FALSE, 0, &yaw) ||
      !get_number (r, f[3], "pitch", FALSE, 0, &pitch))
    return FALSE;
  pl_path_add_key (data, t, eye, yaw, pitch);
  return TRUE;
}

/* The fields of a path; a path file has "format" and "version" besides. */
static PlPath *
read_path_fields (Reader *r, const cJSON *v, gboolean file)
{
  static const char *const names[] = { "name", "fov", "frames", "keys", "format", "version" };
  const cJSON *f[G_N_ELEMENTS (names)];
  g_autofree char *name = NULL;
  double fov;
  guint frames;
  if (!take_fields (r, v, names, G_N_ELEMENTS (names) - (file ? 0 : 2), f) ||
      !get_string (r, f[0], "name", "", &name) ||
      !get_number (r, f[1], "fov", TRUE, 0, &fov) ||
      !get_index (r, f[2], "frames", &frames))
    return NULL;
  PlPath *path = pl_path_new (name, fov, frames);
  if (!read_array (r, f[3], "keys", TRUE, read_key, path))
    g_clear_pointer (&path, pl_path_free);
  return path;
}

static gboolean
read_scene_path (Reader *r, const cJSON *v, gpointer data)
{
  PlPath *path = read_path_fields (r, v, FALSE);
  if (path != NULL)
    pl_scene_add_path (data, path);
  return path != NULL;
}

static gboolean
read_scene (Reader *r, const cJSON *root, PlScene *s)
{
  static const char *const names[] = { "format", "version", "name", "storeys", "walls", "openings",
                                       "cells", "portals", "objects", "lights", "paths" };
  static const ReadFunc readers[] = { read_storey, read_wall, read_opening, read_cell,
                                      read_portal, read_object, read_light, read_scene_path };
  const cJSON *f[G_N_ELEMENTS (names)];
  char *name = NULL;
  if (!check_header (r, root, "portolan-scene") ||
      !take_fields (r, root, names, G_N_ELEMENTS (names), f) ||
      !get_string (r, f[2], "name", "", &name))
    return FALSE;
  g_free (s->name);
  s->name = name;
  for (guint k = 0; k < G_N_ELEMENTS (readers); k++)
    if (!read_array (r, f[3 + k], names[3 + k], FALSE, readers[k], s))
      return FALSE;
  return TRUE;
}

/* Turns "PATH: message" into "FILE:LINE:COLUMN: PATH: message" by locating PATH in the text. */
static void
set_located_error (GError **error, const char *text, gsize len, const char *display, const GError *inner)
{
  if (inner == NULL)
    {
      g_set_error (error, PL_SCENE_ERROR, PL_SCENE_ERROR_FIELD, "%s:1:1: invalid file", display);
      return;
    }
  gsize plen = pl_json_path_prefix (inner->message);
  g_autofree char *path = g_strndup (inner->message, plen);
  guint line, column;
  pl_json_line_column (text, len, pl_json_locate (text, len, path), &line, &column);
  g_set_error (error, PL_SCENE_ERROR, inner->code, "%s:%u:%u: %s", display, line, column, inner->message);
}

static void G_GNUC_PRINTF (7, 8)
set_error_at (GError **error, PlSceneError code, const char *text, gsize len, gsize offset,
              const char *display, const char *format, ...)
{
  va_list args;
  va_start (args, format);
  g_autofree char *msg = g_strdup_vprintf (format, args);
  va_end (args);
  guint line, column;
  pl_json_line_column (text, len, offset, &line, &column);
  g_set_error (error, PL_SCENE_ERROR, code, "%s:%u:%u: %s", display, line, column, msg);
}

/* The gates before the typed reader: size, NUL bytes, emptiness, depth,
 * syntax, trailing data. Returns the parsed tree or NULL with an error. */
static cJSON *
parse_text (const char *text, gsize len, const char *display, GError **error)
{
  if (len > MAX_FILE_SIZE)
    {
      g_set_error (error, PL_SCENE_ERROR, PL_SCENE_ERROR_PARSE, "%s:1:1: file is too large (%" G_GSIZE_FORMAT
                   " bytes, at most %" G_GSIZE_FORMAT ")", display, len, MAX_FILE_SIZE);
      return NULL;
    }
  const char *nul = memchr (text, '\0', len);
  if (nul != NULL)
    {
      set_error_at (error, PL_SCENE_ERROR_PARSE, text, len, (gsize) (nul - text), display,
                    "NUL byte in the file (not a JSON text)");
      return NULL;
    }
  gsize i = 0;
  while (i < len && (guchar) text[i] <= 32)
    i++;
  if (i == len)
    {
      set_error_at (error, PL_SCENE_ERROR_PARSE, text, len, len, display, "empty file (expected a JSON object)");
      return NULL;
    }
  gsize deep;
  if (!pl_json_check_depth (text, len, PL_JSON_MAX_DEPTH, &deep))
    {
      set_error_at (error, PL_SCENE_ERROR_PARSE, text, len, deep, display,
                    "nesting deeper than %d levels", PL_JSON_MAX_DEPTH);
      return NULL;
    }
  const char *end = NULL;
  cJSON *root = cJSON_ParseWithLengthOpts (text, len, &end, FALSE);
  gsize at = end != NULL && end >= text && end <= text + len ? (gsize) (end - text) : len;
  if (root == NULL)
    {
      /* cJSON says only where it stopped (inside strings one byte late);
       * the grammar scan names the offending byte and what was expected. */
      gsize where;
      const char *what = pl_json_syntax_error (text, len, &where);
      at = MIN (at, len - 1);
      if (what != NULL)
        set_error_at (error, PL_SCENE_ERROR_PARSE, text, len, where, display, "%s", what);
      else if (g_ascii_isprint (text[at]))
        set_error_at (error, PL_SCENE_ERROR_PARSE, text, len, at, display, "JSON syntax error at '%c'", text[at]);
      else
        set_error_at (error, PL_SCENE_ERROR_PARSE, text, len, at, display, "JSON syntax error at byte 0x%02x",
                      (guchar) text[at]);
      return NULL;
    }
  while (at < len && (guchar) text[at] <= 32)
    at++;
  if (at < len)
    {
      set_error_at (error, PL_SCENE_ERROR_PARSE, text, len, at, display, "unexpected data after the JSON value");
      cJSON_Delete (root);
      return NULL;
    }
  return root;
}

PlScene *
pl_scene_load_from_data (const char *data, gsize len, const char *display_name,
                         PlCatalog *catalog, GError **error)
{
  g_return_val_if_fail (data != NULL || len == 0, NULL);
  const char *display = display_name ? display_name : "<data>";
  cJSON *root = parse_text (data ? data : "", len, display, error);
  if (root == NULL)
    return NULL;
  PlScene *s = pl_scene_new (catalog);
  Reader r = { 0 };
  gboolean ok = read_scene (&r, root, s);
  cJSON_Delete (root);
  if (ok)
    {
      pl_scene_finish (s);
      ok = pl_scene_validate (s, &r.error);
    }
  if (!ok)
    {
      set_located_error (error, data, len, display, r.error);
      g_clear_error (&r.error);
      pl_scene_free (s);
      return NULL;
    }
  /* A freshly loaded scene has no edit history. */
  s->revision = 0;
  return s;
}

/* Reads a whole file, refusing an oversized one before reading it. */
static char *
read_file (const char *path, gsize *len, GError **error)
{
  int fd = g_open (path, O_RDONLY | O_CLOEXEC, 0);
  struct stat st;
  if (fd < 0 || fstat (fd, &st) != 0)
    {
      int err = errno;
      if (fd >= 0)
        close (fd);
      g_set_error (error, PL_SCENE_ERROR, PL_SCENE_ERROR_IO, "%s: cannot open the file: %s", path, g_strerror (err));
      return NULL;
    }
  if (S_ISDIR (st.st_mode) || (guint64) st.st_size > MAX_FILE_SIZE)
    {
      close (fd);
      if (S_ISDIR (st.st_mode))
        g_set_error (error, PL_SCENE_ERROR, PL_SCENE_ERROR_IO, "%s: cannot open the file: %s", path, g_strerror (EISDIR));
      else
        g_set_error (error, PL_SCENE_ERROR, PL_SCENE_ERROR_PARSE, "%s:1:1: file is too large (%" G_GUINT64_FORMAT
                     " bytes, at most %" G_GSIZE_FORMAT ")", path, (guint64) st.st_size, MAX_FILE_SIZE);
      return NULL;
    }
  /* Read to the end rather than trusting st_size (pipes, files that grow). */
  GString *buf = g_string_sized_new ((gsize) st.st_size + 1);
  char chunk[65536];
  for (;;)
    {
      ssize_t n = read (fd, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR)
        continue;
      if (n < 0)
        {
          int err = errno;
          close (fd);
          g_string_free (buf, TRUE);
          g_set_error (error, PL_SCENE_ERROR, PL_SCENE_ERROR_IO, "%s: cannot read the file: %s", path, g_strerror (err));
          return NULL;
        }
      if (n == 0)
        break;
      if (buf->len + (gsize) n > MAX_FILE_SIZE)
        {
          close (fd);
          g_string_free (buf, TRUE);
          g_set_error (error, PL_SCENE_ERROR, PL_SCENE_ERROR_PARSE, "%s:1:1: file is too large (more than %"
                       G_GSIZE_FORMAT " bytes)", path, MAX_FILE_SIZE);
          return NULL;
        }
      g_string_append_len (buf, chunk, n);
    }
  close (fd);
  *len = buf->len;
  return g_string_free (buf, FALSE);
}

PlScene *
pl_scene_load (const char *path, PlCatalog *catalog, GError **error)
{
  gsize len;
  g_autofree char *data = read_file (path, &len, error);
  return data ? pl_scene_load_from_data (data, len, path, catalog, error) : NULL;
}

PlPath *
pl_path_load_from_data (const char *data, gsize len, const char *display_name, GError **error)
{
  g_return_val_if_fail (data != NULL || len == 0, NULL);
  const char *display = display_name ? display_name : "<data>";
  cJSON *root = parse_text (data ? data : "", len, display, error);
  if (root == NULL)
    return NULL;
  Reader r = { 0 };
  PlPath *path = check_header (&r, root, "portolan-path") ? read_path_fields (&r, root, TRUE) : NULL;
  cJSON_Delete (root);
  if (path != NULL && !pl_path_validate (path, &r.error))
    g_clear_pointer (&path, pl_path_free);
  if (path == NULL)
    {
      set_located_error (error, data, len, display, r.error);
      g_clear_error (&r.error);
    }
  return path;
}

PlPath *
pl_path_load (const char *path, GError **error)
{
  gsize len;
  g_autofree char *data = read_file (path, &len, error);
  return data ? pl_path_load_from_data (data, len, path, error) : NULL;
}
