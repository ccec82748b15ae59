/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-scene-io.c: loading scene and path files (docs/scene-format.md).
 *
 * The text goes through four gates, each refusing the whole file: size and
 * NUL bytes, nesting depth (before cJSON recurses), cJSON's parser, then a
 * typed reader that builds a fresh PlScene field by field, followed by
 * pl_scene_finish() and pl_scene_validate(). Every message is first written
 * as "JSON.PATH: what is wrong"; one function then turns the path into
 * "FILE:LINE:COLUMN: " by re-scanning the text (pl-json-locate.h). The
 * typed getters live in pl-json-read.c, writing in pl-scene-write.c. */
#define G_LOG_DOMAIN "pl-scene-io"
#include "config.h"

#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <glib/gstdio.h>

#include "pl-scene-io.h"
#include "pl-catalog.h"
#include "pl-json-locate.h"
#include "pl-scene-io-private.h"

/* Largest file the loaders read: cJSON needs about ten times the text in nodes. */
#define MAX_FILE_SIZE ((gsize) 256 << 20)

static const char *const opening_kind_names[] = { "door", "window" };
static const char *const hinge_names[] = { "start", "end" };
/* Cell and portal kinds are named by pl-scene.c, in enumeration order. */
#define CELL_KIND_NAMES { pl_cell_kind_to_string (PL_CELL_ROOM), pl_cell_kind_to_string (PL_CELL_CORRIDOR), \
                          pl_cell_kind_to_string (PL_CELL_OPEN_AREA), pl_cell_kind_to_string (PL_CELL_STAIRWELL) }
#define PORTAL_KIND_NAMES { pl_portal_kind_to_string (PL_PORTAL_OPEN), pl_portal_kind_to_string (PL_PORTAL_DOOR), \
                            pl_portal_kind_to_string (PL_PORTAL_WINDOW), pl_portal_kind_to_string (PL_PORTAL_STAIR) }

static gboolean
read_storey (PlJsonReader *r, const cJSON *v, gpointer data)
{
  static const char *const names[] = { "name", "elevation", "height" };
  const cJSON *f[G_N_ELEMENTS (names)];
  g_autofree char *name = NULL;
  double elevation, height;
  if (!_pl_json_fields (r, v, names, G_N_ELEMENTS (names), f) ||
      !_pl_json_string (r, f[0], "name", "", &name) ||
      !_pl_json_number (r, f[1], "elevation", TRUE, 0, &elevation) ||
      !_pl_json_number (r, f[2], "height", TRUE, 0, &height))
    return FALSE;
  pl_scene_add_storey (data, name, elevation, height);
  return TRUE;
}

static gboolean
read_wall (PlJsonReader *r, const cJSON *v, gpointer data)
{
  static const char *const names[] = { "storey", "a", "b", "thickness", "height" };
  const cJSON *f[G_N_ELEMENTS (names)];
  guint storey;
  PlVec2 a, b;
  double thickness, height;
  if (!_pl_json_fields (r, v, names, G_N_ELEMENTS (names), f) ||
      !_pl_json_index (r, f[0], "storey", &storey) ||
      !_pl_json_vec2 (r, f[1], "a", &a) ||
      !_pl_json_vec2 (r, f[2], "b", &b) ||
      !_pl_json_number (r, f[3], "thickness", TRUE, 0, &thickness) ||
      !_pl_json_number (r, f[4], "height", TRUE, 0, &height))
    return FALSE;
  pl_scene_add_wall (data, storey, a, b, thickness, height);
  return TRUE;
}

static gboolean
read_opening (PlJsonReader *r, const cJSON *v, gpointer data)
{
  static const char *const names[] = { "kind", "wall", "offset", "width", "sill", "head", "open", "hinge", "swing" };
  const cJSON *f[G_N_ELEMENTS (names)];
  PlOpening op = { 0 };
  int kind, hinge;
  double swing;
  if (!_pl_json_fields (r, v, names, G_N_ELEMENTS (names), f) ||
      !_pl_json_enum (r, f[0], "kind", opening_kind_names, 2, "opening kind", -1, &kind) ||
      !_pl_json_index (r, f[1], "wall", &op.wall) ||
      !_pl_json_number (r, f[2], "offset", TRUE, 0, &op.offset) ||
      !_pl_json_number (r, f[3], "width", TRUE, 0, &op.width) ||
      !_pl_json_number (r, f[4], "sill", FALSE, 0, &op.sill) ||
      !_pl_json_number (r, f[5], "head", TRUE, 0, &op.head) ||
      !_pl_json_bool (r, f[6], "open", FALSE, &op.open) ||
      !_pl_json_enum (r, f[7], "hinge", hinge_names, 2, "hinge", PL_HINGE_START, &hinge) ||
      !_pl_json_number (r, f[8], "swing", FALSE, 1, &swing))
    return FALSE;
  if (swing != 1 && swing != -1)
    return _pl_json_fail (r, PL_SCENE_ERROR_FIELD, "swing", "swing must be 1 or -1 (found %.15g)", swing);
  op.kind = (PlOpeningKind) kind;
  op.hinge = (PlHinge) hinge;
  op.swing = (int) swing;
  pl_scene_add_opening (data, &op);
  return TRUE;
}

typedef PL_ARRAY (PlVec2) Vec2Array;

static gboolean
read_vertex (PlJsonReader *r, const cJSON *v, gpointer data)
{
  PlVec2 *p = PL_ARRAY_PUSH (*(Vec2Array *) data);
  return _pl_json_vec2 (r, v, NULL, p);
}

static gboolean
read_cell (PlJsonReader *r, const cJSON *v, gpointer data)
{
  static const char *const names[] = { "name", "kind", "storey", "polygon" };
  const cJSON *f[G_N_ELEMENTS (names)];
  g_autofree char *name = NULL;
  int kind;
  guint storey;
  const char *const kinds[] = CELL_KIND_NAMES;
  Vec2Array polygon = { 0 };
  gboolean ok = _pl_json_fields (r, v, names, G_N_ELEMENTS (names), f) &&
                _pl_json_string (r, f[0], "name", "", &name) &&
                _pl_json_enum (r, f[1], "kind", kinds, G_N_ELEMENTS (kinds), "cell kind", PL_CELL_ROOM, &kind) &&
                _pl_json_index (r, f[2], "storey", &storey) &&
                _pl_json_array (r, f[3], "polygon", TRUE, read_vertex, &polygon);
  if (ok)
    pl_scene_add_cell (data, name, (PlCellKind) kind, storey, polygon.v, polygon.n);
  PL_ARRAY_CLEAR (polygon);
  return ok;
}

static gboolean
read_portal (PlJsonReader *r, const cJSON *v, gpointer data)
{
  static const char *const names[] = { "kind", "cells", "a", "b", "opening" };
  const cJSON *f[G_N_ELEMENTS (names)];
  int kind;
  guint cell[2];
  PlVec2 a = { 0, 0 }, b = { 0, 0 };
  gint opening = -1;
  const char *const kinds[] = PORTAL_KIND_NAMES;
  if (!_pl_json_fields (r, v, names, G_N_ELEMENTS (names), f) ||
      !_pl_json_enum (r, f[0], "kind", kinds, G_N_ELEMENTS (kinds), "portal kind", -1, &kind))
    return FALSE;
  if (!cJSON_IsArray (f[1]) || cJSON_GetArraySize (f[1]) != 2)
    return f[1] == NULL ? _pl_json_missing (r, "cells")
                        : _pl_json_fail (r, PL_SCENE_ERROR_FIELD, "cells", "expected an array of 2 cell indices, found %s",
                                       cJSON_IsArray (f[1]) ? "an array of another length" : _pl_json_type_name (f[1]));
  gsize old = _pl_json_push (r, "cells");
  for (guint k = 0; k < 2; k++)
    {
      gsize o2 = _pl_json_push_index (r, k);
      gboolean ok = _pl_json_index (r, cJSON_GetArrayItem (f[1], (int) k), NULL, &cell[k]);
      _pl_json_pop (r, o2);
      if (!ok)
        {
          _pl_json_pop (r, old);
          return FALSE;
        }
    }
  _pl_json_pop (r, old);
  /* Stair portals are vertical: their segment is unused and may be left out. */
  gboolean stair = kind == PL_PORTAL_STAIR;
  if ((f[2] != NULL || !stair) && !_pl_json_vec2 (r, f[2], "a", &a))
    return FALSE;
  if ((f[3] != NULL || !stair) && !_pl_json_vec2 (r, f[3], "b", &b))
    return FALSE;
  if (f[4] != NULL && !cJSON_IsNull (f[4]))
    {
      guint index;
      if (!_pl_json_index (r, f[4], "opening", &index))
        return FALSE;
      if (index > G_MAXINT32)
        return _pl_json_fail (r, PL_SCENE_ERROR_FIELD, "opening", "opening index %u is out of range", index);
      opening = (gint) index;
    }
  pl_scene_add_portal (data, (PlPortalKind) kind, cell[0], cell[1], a, b, opening);
  return TRUE;
}

static gboolean
read_object (PlJsonReader *r, const cJSON *v, gpointer data)
{
  static const char *const names[] = { "type", "storey", "position", "yaw", "scale" };
  static const double unit[3] = { 1, 1, 1 };
  const cJSON *f[G_N_ELEMENTS (names)];
  PlScene *s = data;
  g_autofree char *type_name_str = NULL;
  guint type, storey;
  PlVec3 position, scale;
  double yaw;
  if (!_pl_json_fields (r, v, names, G_N_ELEMENTS (names), f))
    return FALSE;
  if (f[0] == NULL)
    return _pl_json_missing (r, "type");
  if (!_pl_json_string (r, f[0], "type", "", &type_name_str))
    return FALSE;
  if (!pl_catalog_lookup (s->catalog, type_name_str, &type))
    {
      g_autofree char *esc = g_strescape (type_name_str, NULL);
      return _pl_json_fail (r, PL_SCENE_ERROR_REFERENCE, "type", "unknown furniture type \"%.64s\"", esc);
    }
  if (!_pl_json_index (r, f[1], "storey", &storey) ||
      !_pl_json_vec3 (r, f[2], "position", NULL, &position) ||
      !_pl_json_number (r, f[3], "yaw", FALSE, 0, &yaw) ||
      !_pl_json_vec3 (r, f[4], "scale", unit, &scale))
    return FALSE;
  pl_scene_add_object (s, type, storey, position, yaw, scale);
  return TRUE;
}

static gboolean
read_light (PlJsonReader *r, const cJSON *v, gpointer data)
{
  static const char *const names[] = { "storey", "position", "color", "intensity" };
  static const double white[3] = { 1, 1, 1 };
  const cJSON *f[G_N_ELEMENTS (names)];
  PlScene *s = data;
  guint storey;
  PlVec3 position, color;
  double intensity;
  if (!_pl_json_fields (r, v, names, G_N_ELEMENTS (names), f) ||
      !_pl_json_index (r, f[0], "storey", &storey) ||
      !_pl_json_vec3 (r, f[1], "position", NULL, &position) ||
      !_pl_json_vec3 (r, f[2], "color", white, &color) ||
      !_pl_json_number (r, f[3], "intensity", FALSE, 1, &intensity))
    return FALSE;
  guint index = pl_scene_add_light (s, storey, position, intensity);
  PlLight *l = &s->lights.v[index];
  l->color[0] = color.x;
  l->color[1] = color.y;
  l->color[2] = color.z;
  return TRUE;
}

static gboolean
read_key (PlJsonReader *r, const cJSON *v, gpointer data)
{
  static const char *const names[] = { "t", "eye", "yaw", "pitch" };
  const cJSON *f[G_N_ELEMENTS (names)];
  double t, yaw, pitch;
  PlVec3 eye;
  if (!_pl_json_fields (r, v, names, G_N_ELEMENTS (names), f) ||
      !_pl_json_number (r, f[0], "t", TRUE, 0, &t) ||
      !_pl_json_vec3 (r, f[1], "eye", NULL, &eye) ||
      !_pl_json_number (r, f[2], "yaw", FALSE, 0, &yaw) ||
      !_pl_json_number (r, f[3], "pitch", FALSE, 0, &pitch))
    return FALSE;
  pl_path_add_key (data, t, eye, yaw, pitch);
  return TRUE;
}

/* The fields of a path; a path file has "format" and "version" besides. */
static PlPath *
read_path_fields (PlJsonReader *r, const cJSON *v, gboolean file)
{
  static const char *const names[] = { "name", "fov", "frames", "keys", "format", "version" };
  const cJSON *f[G_N_ELEMENTS (names)];
  g_autofree char *name = NULL;
  double fov;
  guint frames;
  if (!_pl_json_fields (r, v, names, G_N_ELEMENTS (names) - (file ? 0 : 2), f) ||
      !_pl_json_string (r, f[0], "name", "", &name) ||
      !_pl_json_number (r, f[1], "fov", TRUE, 0, &fov) ||
      !_pl_json_index (r, f[2], "frames", &frames))
    return NULL;
  PlPath *path = pl_path_new (name, fov, frames);
  if (!_pl_json_array (r, f[3], "keys", TRUE, read_key, path))
    g_clear_pointer (&path, pl_path_free);
  return path;
}

static gboolean
read_scene_path (PlJsonReader *r, const cJSON *v, gpointer data)
{
  PlPath *path = read_path_fields (r, v, FALSE);
  if (path != NULL)
    pl_scene_add_path (data, path);
  return path != NULL;
}

static gboolean
read_scene (PlJsonReader *r, const cJSON *root, PlScene *s)
{
  static const char *const names[] = { "format", "version", "name", "storeys", "walls", "openings",
                                       "cells", "portals", "objects", "lights", "paths" };
  static const PlJsonReadFunc readers[] = { read_storey, read_wall, read_opening, read_cell,
                                      read_portal, read_object, read_light, read_scene_path };
  const cJSON *f[G_N_ELEMENTS (names)];
  char *name = NULL;
  if (!_pl_json_header (r, root, "portolan-scene") ||
      !_pl_json_fields (r, root, names, G_N_ELEMENTS (names), f) ||
      !_pl_json_string (r, f[2], "name", "", &name))
    return FALSE;
  g_free (s->name);
  s->name = name;
  for (guint k = 0; k < G_N_ELEMENTS (readers); k++)
    if (!_pl_json_array (r, f[3 + k], names[3 + k], FALSE, readers[k], s))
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
  /* The end pointer is cJSON's error position without reading its global
   * cJSON_GetErrorPtr() (cJSON still writes that global, so two threads
   * parsing at once race on it harmlessly). */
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
  PlJsonReader r = { 0 };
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
  PlJsonReader r = { 0 };
  PlPath *path = _pl_json_header (&r, root, "portolan-path") ? read_path_fields (&r, root, TRUE) : NULL;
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
