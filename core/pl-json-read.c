/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-json-read.c: typed, path-tracking field access on a cJSON tree, shared
 * by the scene and path loaders (pl-scene-io-private.h). Each getter checks
 * one value's JSON type and range and, on failure, records the first error
 * as "JSON.PATH: what is wrong"; the loader adds the file position. */
#define G_LOG_DOMAIN "pl-scene-io"
#include "config.h"

#include <math.h>
#include <stdarg.h>
#include <string.h>

#include "pl-scene-io-private.h"

gsize
_pl_json_push (PlJsonReader *r, const char *field)
{
  gsize old = r->plen;
  if (field != NULL)
    r->plen += g_snprintf (r->path + r->plen, sizeof r->path - r->plen, "%s%s", r->plen ? "." : "", field);
  r->plen = MIN (r->plen, sizeof r->path - 1);
  return old;
}

gsize
_pl_json_push_index (PlJsonReader *r, guint index)
{
  gsize old = r->plen;
  r->plen += g_snprintf (r->path + r->plen, sizeof r->path - r->plen, "[%u]", index);
  r->plen = MIN (r->plen, sizeof r->path - 1);
  return old;
}

void
_pl_json_pop (PlJsonReader *r, gsize old)
{
  r->plen = old;
  r->path[old] = '\0';
}

/* Records the first error, at the current path extended by `field` (may be NULL). */
gboolean
_pl_json_fail (PlJsonReader *r, PlSceneError code, const char *field, const char *format, ...)
{
  if (r->error != NULL)
    return FALSE;
  va_list args;
  va_start (args, format);
  char *msg = g_strdup_vprintf (format, args);
  va_end (args);
  gsize old = _pl_json_push (r, field);
  if (r->plen > 0)
    r->error = g_error_new (PL_SCENE_ERROR, code, "%s: %s", r->path, msg);
  else
    r->error = g_error_new_literal (PL_SCENE_ERROR, code, msg);
  _pl_json_pop (r, old);
  g_free (msg);
  return FALSE;
}

const char *
_pl_json_type_name (const cJSON *v)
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
gboolean
_pl_json_fields (PlJsonReader *r, const cJSON *obj, const char *const *names, guint n, const cJSON **slot)
{
  if (!cJSON_IsObject (obj))
    return _pl_json_fail (r, PL_SCENE_ERROR_FIELD, NULL, "expected an object, found %s", _pl_json_type_name (obj));
  memset (slot, 0, n * sizeof *slot);
  for (const cJSON *c = obj->child; c != NULL; c = c->next)
    {
      const char *key = c->string ? c->string : "";
      guint k = 0;
      while (k < n && strcmp (names[k], key) != 0)
        k++;
      gboolean plain = is_identifier (key) && strlen (key) < 64;
      if (k == n && plain)
        return _pl_json_fail (r, PL_SCENE_ERROR_FIELD, key, "unknown field");
      if (k == n)
        {
          g_autofree char *esc = g_strescape (key, NULL);
          return _pl_json_fail (r, PL_SCENE_ERROR_FIELD, NULL, "unknown field \"%.64s\"", esc);
        }
      if (slot[k] != NULL)
        return _pl_json_fail (r, PL_SCENE_ERROR_FIELD, key, "field appears twice");
      slot[k] = c;
    }
  return TRUE;
}

gboolean
_pl_json_missing (PlJsonReader *r, const char *field)
{
  return _pl_json_fail (r, PL_SCENE_ERROR_FIELD, field, "missing field");
}

/* Any number: finite and within ±PL_SCENE_MAX_COORD (sizes are narrowed by the validator). */
gboolean
_pl_json_number (PlJsonReader *r, const cJSON *v, const char *field, gboolean required, double def, double *out)
{
  if (v == NULL)
    {
      *out = def;
      return !required || _pl_json_missing (r, field);
    }
  if (!cJSON_IsNumber (v))
    return _pl_json_fail (r, PL_SCENE_ERROR_FIELD, field, "expected a number, found %s", _pl_json_type_name (v));
  double d = v->valuedouble;
  if (!isfinite (d))
    return _pl_json_fail (r, PL_SCENE_ERROR_FIELD, field, "number is out of range (it overflows to infinity)");
  if (fabs (d) > PL_SCENE_MAX_COORD)
    return _pl_json_fail (r, PL_SCENE_ERROR_FIELD, field, "number %.15g is out of range (|x| > %.15g)", d, PL_SCENE_MAX_COORD);
  *out = d;
  return TRUE;
}

gboolean
_pl_json_index (PlJsonReader *r, const cJSON *v, const char *field, guint *out)
{
  if (v == NULL)
    return _pl_json_missing (r, field);
  if (!cJSON_IsNumber (v))
    return _pl_json_fail (r, PL_SCENE_ERROR_FIELD, field, "expected a non-negative integer, found %s", _pl_json_type_name (v));
  double d = v->valuedouble;
  if (!(d >= 0 && d <= G_MAXUINT32 && d == floor (d)))
    return _pl_json_fail (r, PL_SCENE_ERROR_FIELD, field, "expected a non-negative integer, found %.15g", d);
  *out = (guint) d;
  return TRUE;
}

gboolean
_pl_json_string (PlJsonReader *r, const cJSON *v, const char *field, const char *def, char **out)
{
  if (v == NULL)
    {
      *out = g_strdup (def);
      return TRUE;
    }
  if (!cJSON_IsString (v) || v->valuestring == NULL)
    return _pl_json_fail (r, PL_SCENE_ERROR_FIELD, field, "expected a string, found %s", _pl_json_type_name (v));
  if (!g_utf8_validate (v->valuestring, -1, NULL))
    return _pl_json_fail (r, PL_SCENE_ERROR_FIELD, field, "string is not valid UTF-8");
  *out = g_strdup (v->valuestring);
  return TRUE;
}

gboolean
_pl_json_bool (PlJsonReader *r, const cJSON *v, const char *field, gboolean def, gboolean *out)
{
  *out = def;
  if (v == NULL)
    return TRUE;
  if (!cJSON_IsBool (v))
    return _pl_json_fail (r, PL_SCENE_ERROR_FIELD, field, "expected true or false, found %s", _pl_json_type_name (v));
  *out = cJSON_IsTrue (v);
  return TRUE;
}

/* A string naming one of names[0..n); `what` names the enumeration in messages. */
gboolean
_pl_json_enum (PlJsonReader *r, const cJSON *v, const char *field, const char *const *names, guint n,
          const char *what, int def, int *out)
{
  *out = def;
  if (v == NULL)
    return def >= 0 || _pl_json_missing (r, field);
  if (!cJSON_IsString (v) || v->valuestring == NULL)
    return _pl_json_fail (r, PL_SCENE_ERROR_FIELD, field, "expected a string, found %s", _pl_json_type_name (v));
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
  _pl_json_fail (r, PL_SCENE_ERROR_FIELD, field, "unknown %s \"%.64s\" (expected %s)", what, esc, list->str);
  g_string_free (list, TRUE);
  return FALSE;
}

/* An array of exactly n numbers; a missing field takes def[] when given. */
static gboolean
get_numbers (PlJsonReader *r, const cJSON *v, const char *field, guint n, const double *def, double *out)
{
  static const char *const shapes[] = { "", "[x]", "[x, y]", "[x, y, z]" };
  if (v == NULL)
    {
      if (def == NULL)
        return _pl_json_missing (r, field);
      memcpy (out, def, n * sizeof *out);
      return TRUE;
    }
  if (!cJSON_IsArray (v) || cJSON_GetArraySize (v) != (int) n)
    return _pl_json_fail (r, PL_SCENE_ERROR_FIELD, field, "expected an array of %u numbers %s, found %s",
                        n, shapes[MIN (n, 3u)], cJSON_IsArray (v) ? "an array of another length" : _pl_json_type_name (v));
  gsize old = _pl_json_push (r, field);
  guint k = 0;
  gboolean ok = TRUE;
  for (const cJSON *c = v->child; c != NULL && ok; c = c->next, k++)
    {
      gsize o2 = _pl_json_push_index (r, k);
      ok = _pl_json_number (r, c, NULL, TRUE, 0, &out[k]);
      _pl_json_pop (r, o2);
    }
  _pl_json_pop (r, old);
  return ok;
}

gboolean
_pl_json_vec2 (PlJsonReader *r, const cJSON *v, const char *field, PlVec2 *out)
{
  double d[2];
  if (!get_numbers (r, v, field, 2, NULL, d))
    return FALSE;
  *out = pl_vec2 (d[0], d[1]);
  return TRUE;
}

gboolean
_pl_json_vec3 (PlJsonReader *r, const cJSON *v, const char *field, const double *def, PlVec3 *out)
{
  double d[3];
  if (!get_numbers (r, v, field, 3, def, d))
    return FALSE;
  *out = pl_vec3 (d[0], d[1], d[2]);
  return TRUE;
}

gboolean
_pl_json_array (PlJsonReader *r, const cJSON *v, const char *field, gboolean required, PlJsonReadFunc read, gpointer data)
{
  if (v == NULL)
    return !required || _pl_json_missing (r, field);
  if (!cJSON_IsArray (v))
    return _pl_json_fail (r, PL_SCENE_ERROR_FIELD, field, "expected an array, found %s", _pl_json_type_name (v));
  gsize old = _pl_json_push (r, field);
  guint i = 0;
  gboolean ok = TRUE;
  for (const cJSON *c = v->child; c != NULL && ok; c = c->next, i++)
    {
      gsize o2 = _pl_json_push_index (r, i);
      ok = read (r, c, data);
      _pl_json_pop (r, o2);
    }
  _pl_json_pop (r, old);
  return ok;
}

/* "format" and "version" come first so a foreign file is named as such
 * before its fields are judged. */
gboolean
_pl_json_header (PlJsonReader *r, const cJSON *root, const char *format)
{
  if (!cJSON_IsObject (root))
    return _pl_json_fail (r, PL_SCENE_ERROR_FORMAT, NULL, "expected a JSON object at the top level, found %s",
                        _pl_json_type_name (root));
  const cJSON *f = cJSON_GetObjectItemCaseSensitive (root, "format");
  const cJSON *v = cJSON_GetObjectItemCaseSensitive (root, "version");
  if (f == NULL)
    return _pl_json_fail (r, PL_SCENE_ERROR_FORMAT, "format", "missing field (not a %s file)", format);
  if (!cJSON_IsString (f) || f->valuestring == NULL)
    return _pl_json_fail (r, PL_SCENE_ERROR_FORMAT, "format", "expected the string \"%s\", found %s", format, _pl_json_type_name (f));
  if (strcmp (f->valuestring, format) != 0)
    {
      g_autofree char *esc = g_strescape (f->valuestring, NULL);
      return _pl_json_fail (r, PL_SCENE_ERROR_FORMAT, "format", "not a %s file (format is \"%.64s\")", format, esc);
    }
  if (v == NULL)
    return _pl_json_fail (r, PL_SCENE_ERROR_FORMAT, "version", "missing field");
  if (!cJSON_IsNumber (v))
    return _pl_json_fail (r, PL_SCENE_ERROR_FORMAT, "version", "expected an integer, found %s", _pl_json_type_name (v));
  if (v->valuedouble != 1)
    return _pl_json_fail (r, PL_SCENE_ERROR_FORMAT, "version", "unsupported version %.15g (this program reads version 1)",
                        v->valuedouble);
  return TRUE;
}
