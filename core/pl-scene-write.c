/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-scene-write.c: the canonical serialization of scenes and paths, and
 * atomic file replacement.
 *
 * The text is produced directly rather than through a cJSON tree: the layout
 * is fixed (one entity per line, keys in the documented order, which also
 * makes error positions point at a useful line), memory stays proportional to
 * the output for scenes of a million objects, and numbers are printed exactly.
 * cJSON 1.7's printer accepts a 15-digit form when it reads back within a
 * relative DBL_EPSILON, which is not exact (0.1 + 0.2 would come back as 0.3),
 * so numbers here use the shortest of 15, 16 and 17 significant digits that
 * reads back bit for bit. The result is still plain JSON that cJSON parses. */
#define G_LOG_DOMAIN "pl-scene-io"
#include "config.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <unistd.h>
#include <glib/gstdio.h>

#include "pl-scene-io.h"
#include "pl-catalog.h"

/* Integers (below 2^53) print as integers, -0 as "-0" so its sign survives,
 * other values with the fewest digits that read back exactly, in the C
 * locale whatever the process locale is. A non-finite value (only possible in
 * a scene that fails pl_scene_validate) prints as null, which no loader
 * accepts, rather than as a number it is not. */
static void
put_number (GString *out, double v)
{
  static const char *const formats[] = { "%.15g", "%.16g", "%.17g" };
  char buf[G_ASCII_DTOSTR_BUF_SIZE];
  if (!isfinite (v))
    {
      g_string_append (out, "null");
      return;
    }
  if (v == 0)
    {
      g_string_append (out, signbit (v) ? "-0" : "0");
      return;
    }
  if (v == floor (v) && fabs (v) < 9007199254740992.0)
    {
      g_string_append_printf (out, "%" G_GINT64_FORMAT, (gint64) v);
      return;
    }
  for (guint k = 0; k < G_N_ELEMENTS (formats); k++)
    {
      g_ascii_formatd (buf, sizeof buf, formats[k], v);
      if (g_ascii_strtod (buf, NULL) == v)
        break;
    }
  g_string_append (out, buf);
}

/* JSON string escaping; UTF-8 passes through unchanged. */
static void
put_string (GString *out, const char *s)
{
  g_string_append_c (out, '"');
  for (const guchar *p = (const guchar *) (s ? s : ""); *p; p++)
    switch (*p)
      {
      case '"': g_string_append (out, "\\\""); break;
      case '\\': g_string_append (out, "\\\\"); break;
      case '\n': g_string_append (out, "\\n"); break;
      case '\r': g_string_append (out, "\\r"); break;
      case '\t': g_string_append (out, "\\t"); break;
      case '\b': g_string_append (out, "\\b"); break;
      case '\f': g_string_append (out, "\\f"); break;
      default:
        if (*p < 0x20)
          g_string_append_printf (out, "\\u%04x", *p);
        else
          g_string_append_c (out, (char) *p);
      }
  g_string_append_c (out, '"');
}

static void
put_key (GString *out, const char *key, gboolean first)
{
  if (!first)
    g_string_append (out, ", ");
  put_string (out, key);
  g_string_append (out, ": ");
}

static void
put_num_field (GString *out, const char *key, double v, gboolean first)
{
  put_key (out, key, first);
  put_number (out, v);
}

static void
put_vec (GString *out, const char *key, const double *v, guint n)
{
  put_key (out, key, FALSE);
  g_string_append_c (out, '[');
  for (guint k = 0; k < n; k++)
    {
      if (k)
        g_string_append (out, ", ");
      put_number (out, v[k]);
    }
  g_string_append_c (out, ']');
}

static void
put_vec2 (GString *out, const char *key, PlVec2 v)
{
  const double d[2] = { v.x, v.y };
  put_vec (out, key, d, 2);
}

static void
put_vec3 (GString *out, const char *key, PlVec3 v)
{
  const double d[3] = { v.x, v.y, v.z };
  put_vec (out, key, d, 3);
}

/* Opens `"key": [` with one element per line at `indent`; closes with section_end. */
static void
section_begin (GString *out, const char *key, guint n)
{
  g_string_append (out, "  ");
  put_string (out, key);
  g_string_append (out, n ? ": [\n" : ": [");
}

static void
element_end (GString *out, guint i, guint n)
{
  g_string_append (out, i + 1 < n ? ",\n" : "\n");
}

static void
section_end (GString *out, guint n, gboolean last)
{
  g_string_append (out, n ? "  ]" : "]");
  g_string_append (out, last ? "\n" : ",\n");
}

static void
put_key_frame (GString *out, const PlKeyFrame *k)
{
  g_string_append_c (out, '{');
  put_num_field (out, "t", k->t, TRUE);
  put_vec3 (out, "eye", k->eye);
  put_num_field (out, "yaw", k->yaw, FALSE);
  put_num_field (out, "pitch", k->pitch, FALSE);
  g_string_append_c (out, '}');
}

/* name, fov, frames, then "keys": [ one key per line at `indent` spaces ]. */
static void
put_path_body (GString *out, const PlPath *p, const char *sep, guint indent)
{
  put_key (out, "name", TRUE);
  put_string (out, p->name);
  g_string_append (out, sep);
  put_key (out, "fov", TRUE);
  put_number (out, p->fov);
  g_string_append (out, sep);
  put_key (out, "frames", TRUE);
  put_number (out, p->frames);
  g_string_append (out, sep);
  put_key (out, "keys", TRUE);
  g_string_append (out, p->keys.n ? "[\n" : "[]");
  for (guint i = 0; i < p->keys.n; i++)
    {
      for (guint k = 0; k < indent; k++)
        g_string_append_c (out, ' ');
      put_key_frame (out, &p->keys.v[i]);
      element_end (out, i, p->keys.n);
    }
  if (p->keys.n)
    {
      for (guint k = 0; k + 2 < indent; k++)
        g_string_append_c (out, ' ');
      g_string_append_c (out, ']');
    }
}

static void
put_header (GString *out, const char *format)
{
  g_string_append (out, "{\n  \"format\": ");
  put_string (out, format);
  g_string_append (out, ",\n  \"version\": 1,\n");
}

static void
put_storeys_walls_openings (GString *out, const PlScene *s)
{
  section_begin (out, "storeys", s->storeys.n);
  for (guint i = 0; i < s->storeys.n; i++)
    {
      const PlStorey *st = &s->storeys.v[i];
      g_string_append (out, "    {");
      put_key (out, "name", TRUE);
      put_string (out, st->name);
      put_num_field (out, "elevation", st->elevation, FALSE);
      put_num_field (out, "height", st->height, FALSE);
      g_string_append_c (out, '}');
      element_end (out, i, s->storeys.n);
    }
  section_end (out, s->storeys.n, FALSE);

  section_begin (out, "walls", s->walls.n);
  for (guint i = 0; i < s->walls.n; i++)
    {
      const PlWall *w = &s->walls.v[i];
      g_string_append (out, "    {");
      put_num_field (out, "storey", w->storey, TRUE);
      put_vec2 (out, "a", w->a);
      put_vec2 (out, "b", w->b);
      put_num_field (out, "thickness", w->thickness, FALSE);
      put_num_field (out, "height", w->height, FALSE);
      g_string_append_c (out, '}');
      element_end (out, i, s->walls.n);
    }
  section_end (out, s->walls.n, FALSE);

  section_begin (out, "openings", s->openings.n);
  for (guint i = 0; i < s->openings.n; i++)
    {
      const PlOpening *op = &s->openings.v[i];
      g_string_append (out, "    {");
      put_key (out, "kind", TRUE);
      put_string (out, op->kind == PL_OPENING_WINDOW ? "window" : "door");
      put_num_field (out, "wall", op->wall, FALSE);
      put_num_field (out, "offset", op->offset, FALSE);
      put_num_field (out, "width", op->width, FALSE);
      put_num_field (out, "sill", op->sill, FALSE);
      put_num_field (out, "head", op->head, FALSE);
      put_key (out, "open", FALSE);
      g_string_append (out, op->open ? "true" : "false");
      put_key (out, "hinge", FALSE);
      put_string (out, op->hinge == PL_HINGE_END ? "end" : "start");
      put_num_field (out, "swing", op->swing, FALSE);
      g_string_append_c (out, '}');
      element_end (out, i, s->openings.n);
    }
  section_end (out, s->openings.n, FALSE);
}

static void
put_cells_portals (GString *out, const PlScene *s)
{
  section_begin (out, "cells", s->cells.n);
  for (guint i = 0; i < s->cells.n; i++)
    {
      const PlCell *c = &s->cells.v[i];
      g_string_append (out, "    {");
      put_key (out, "name", TRUE);
      put_string (out, c->name);
      put_key (out, "kind", FALSE);
      put_string (out, pl_cell_kind_to_string (c->kind));
      put_num_field (out, "storey", c->storey, FALSE);
      put_key (out, "polygon", FALSE);
      g_string_append_c (out, '[');
      for (guint k = 0; k < c->polygon.n; k++)
        {
          g_string_append (out, k ? ", [" : "[");
          put_number (out, c->polygon.v[k].x);
          g_string_append (out, ", ");
          put_number (out, c->polygon.v[k].y);
          g_string_append_c (out, ']');
        }
      g_string_append (out, "]}");
      element_end (out, i, s->cells.n);
    }
  section_end (out, s->cells.n, FALSE);

  section_begin (out, "portals", s->portals.n);
  for (guint i = 0; i < s->portals.n; i++)
    {
      const PlPortal *p = &s->portals.v[i];
      const double cells[2] = { p->cell[0], p->cell[1] };
      g_string_append (out, "    {");
      put_key (out, "kind", TRUE);
      put_string (out, pl_portal_kind_to_string (p->kind));
      put_vec (out, "cells", cells, 2);
      put_vec2 (out, "a", p->a);
      put_vec2 (out, "b", p->b);
      put_key (out, "opening", FALSE);
      if (p->opening < 0)
        g_string_append (out, "null");
      else
        put_number (out, p->opening);
      g_string_append_c (out, '}');
      element_end (out, i, s->portals.n);
    }
  section_end (out, s->portals.n, FALSE);
}

static void
put_objects_lights_paths (GString *out, const PlScene *s)
{
  guint n_types = pl_catalog_n_types (s->catalog);
  section_begin (out, "objects", s->objects.n);
  for (guint i = 0; i < s->objects.n; i++)
    {
      const PlObject *o = &s->objects.v[i];
      g_string_append (out, "    {");
      put_key (out, "type", TRUE);
      /* An index outside the catalog is written as a name no catalog has. */
      put_string (out, o->type < n_types ? pl_catalog_get (s->catalog, o->type)->name : "");
      put_num_field (out, "storey", o->storey, FALSE);
      put_vec3 (out, "position", o->position);
      put_num_field (out, "yaw", o->yaw, FALSE);
      put_vec3 (out, "scale", o->scale);
      g_string_append_c (out, '}');
      element_end (out, i, s->objects.n);
    }
  section_end (out, s->objects.n, FALSE);

  section_begin (out, "lights", s->lights.n);
  for (guint i = 0; i < s->lights.n; i++)
    {
      const PlLight *l = &s->lights.v[i];
      g_string_append (out, "    {");
      put_num_field (out, "storey", l->storey, TRUE);
      put_vec3 (out, "position", l->position);
      put_vec (out, "color", l->color, 3);
      put_num_field (out, "intensity", l->intensity, FALSE);
      g_string_append_c (out, '}');
      element_end (out, i, s->lights.n);
    }
  section_end (out, s->lights.n, FALSE);

  section_begin (out, "paths", s->paths.n);
  for (guint i = 0; i < s->paths.n; i++)
    {
      g_string_append (out, "    {");
      put_path_body (out, s->paths.v[i], ", ", 6);
      g_string_append_c (out, '}');
      element_end (out, i, s->paths.n);
    }
  section_end (out, s->paths.n, TRUE);
}

/* Writes every primary field in the documented order; derived fields are
 * not stored. The scene should pass pl_scene_validate(); an invalid one is
 * still written (indices as they are) so that loading it reports the fault. */
char *
pl_scene_to_data (const PlScene *scene, gsize *len)
{
  GString *out = g_string_sized_new (4096 + 96 * (gsize) (scene->objects.n + scene->cells.n + scene->walls.n));
  put_header (out, "portolan-scene");
  g_string_append (out, "  ");
  put_key (out, "name", TRUE);
  put_string (out, scene->name);
  g_string_append (out, ",\n");
  put_storeys_walls_openings (out, scene);
  put_cells_portals (out, scene);
  put_objects_lights_paths (out, scene);
  g_string_append (out, "}\n");
  if (len)
    *len = out->len;
  return g_string_free (out, FALSE);
}

char *
pl_path_to_data (const PlPath *path, gsize *len)
{
  GString *out = g_string_sized_new (256 + 80 * (gsize) path->keys.n);
  put_header (out, "portolan-path");
  g_string_append (out, "  ");
  put_path_body (out, path, ",\n  ", 4);
  g_string_append (out, "\n}\n");
  if (len)
    *len = out->len;
  return g_string_free (out, FALSE);
}

/* Best effort: makes the rename itself durable. Failure loses nothing that
 * the rename has not already made visible, so it is not reported. */
static void
sync_directory (const char *path)
{
  g_autofree char *dir = g_path_get_dirname (path);
  int fd = open (dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0)
    {
      fsync (fd);
      close (fd);
    }
}

/* Writes FILE.tmp-XXXXXX beside the target (same file system, so rename is
 * atomic), fsyncs it and renames it over the target. On any failure the
 * temporary file is removed and the target is left as it was. The new file
 * gets mode 0666 minus the umask. */
gboolean
pl_file_write_atomic (const char *path, const char *data, gsize len, GError **error)
{
  g_autofree char *tmp = g_strdup_printf ("%s.tmp-XXXXXX", path);
  const char *step = "cannot create a temporary file beside it";
  int fd = g_mkstemp_full (tmp, O_WRONLY | O_CLOEXEC, 0666);
  int err;
  if (fd < 0)
    {
      err = errno;
      g_set_error (error, PL_SCENE_ERROR, PL_SCENE_ERROR_IO, "%s: %s: %s", path, step, g_strerror (err));
      return FALSE;
    }
  step = "cannot write";
  for (gsize done = 0; done < len;)
    {
      ssize_t n = write (fd, data + done, MIN (len - done, (gsize) 1 << 30));
      if (n < 0 && errno == EINTR)
        continue;
      if (n <= 0)
        {
          if (n == 0)
            errno = EIO;
          goto fail;
        }
      done += (gsize) n;
    }
  step = "cannot flush to disk";
  if (fsync (fd) != 0)
    goto fail;
  step = "cannot close";
  if (close (fd) != 0)
    {
      fd = -1;
      goto fail;
    }
  fd = -1;
  step = "cannot replace the file";
  if (g_rename (tmp, path) != 0)
    goto fail;
  sync_directory (path);
  return TRUE;

fail:
  err = errno != 0 ? errno : EIO;
  if (fd >= 0)
    close (fd);
  g_unlink (tmp);
  g_set_error (error, PL_SCENE_ERROR, PL_SCENE_ERROR_IO, "%s: %s: %s", path, step, g_strerror (err));
  return FALSE;
}

gboolean
pl_scene_save (const PlScene *scene, const char *path, GError **error)
{
  gsize len;
  g_autofree char *data = pl_scene_to_data (scene, &len);
  return pl_file_write_atomic (path, data, len, error);
}

gboolean
pl_path_save (const PlPath *path, const char *filename, GError **error)
{
  gsize len;
  g_autofree char *data = pl_path_to_data (path, &len);
  return pl_file_write_atomic (filename, data, len, error);
}
