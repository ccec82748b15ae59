/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-json"
#include "config.h"

#include <string.h>

#include "pl-json-locate.h"

/* cJSON treats every byte up to and including the space as whitespace. */
static inline gsize
skip_ws (const guchar *t, gsize len, gsize i)
{
  while (i < len && t[i] <= 32)
    i++;
  return i;
}

static inline gsize
skip_bom (const guchar *t, gsize len)
{
  return len >= 3 && t[0] == 0xEF && t[1] == 0xBB && t[2] == 0xBF ? 3 : 0;
}

/* i is at an opening quote; returns the offset after the closing quote, or
 * len when the string is unterminated. */
static gsize
skip_string (const guchar *t, gsize len, gsize i)
{
  i++;
  while (i < len && t[i] != '"')
    i += t[i] == '\\' ? 2 : 1;
  return i < len ? i + 1 : len;
}

/* Skips one value starting at i (no leading whitespace) without recursion.
 * Always advances at least one byte so callers cannot loop on bad text. */
static gsize
skip_value (const guchar *t, gsize len, gsize i)
{
  if (i >= len)
    return len;
  if (t[i] == '"')
    return skip_string (t, len, i);
  if (t[i] == '{' || t[i] == '[')
    {
      gsize depth = 0;
      while (i < len)
        {
          guchar c = t[i];
          if (c == '"')
            {
              i = skip_string (t, len, i);
              continue;
            }
          if (c == '{' || c == '[')
            depth++;
          else if ((c == '}' || c == ']') && --depth == 0)
            return i + 1;
          i++;
        }
      return len;
    }
  /* Numbers and literals run to the next whitespace or structural byte. */
  gsize start = i;
  while (i < len && t[i] > 32 && t[i] != ',' && t[i] != ']' && t[i] != '}')
    i++;
  return i > start ? i : start + 1;
}

static int
hex_value (guchar c)
{
  if (c >= '0' && c <= '9')
    return c - '0';
  if (c >= 'a' && c <= 'f')
    return c - 'a' + 10;
  if (c >= 'A' && c <= 'F')
    return c - 'A' + 10;
  return -1;
}

/* TRUE when the string at t[i] (an opening quote) decodes to name[0..nlen).
 * Field names are ASCII, so an escape that decodes beyond ASCII never matches. */
static gboolean
key_equals (const guchar *t, gsize len, gsize i, const char *name, gsize nlen)
{
  gsize k = 0;
  i++;
  while (i < len && t[i] != '"')
    {
      int c = t[i];
      if (c == '\\')
        {
          if (i + 1 >= len)
            return FALSE;
          c = t[i + 1];
          i += 2;
          switch (c)
            {
            case 'b': c = '\b'; break;
            case 'f': c = '\f'; break;
            case 'n': c = '\n'; break;
            case 'r': c = '\r'; break;
            case 't': c = '\t'; break;
            case 'u':
              {
                int v = 0;
                if (i + 4 > len)
                  return FALSE;
                for (guint h = 0; h < 4; h++)
                  {
                    int d = hex_value (t[i + h]);
                    if (d < 0)
                      return FALSE;
                    v = v * 16 + d;
                  }
                if (v >= 0x80)
                  return FALSE;
                c = v;
                i += 4;
              }
              break;
            default:
              break;   /* \" \\ \/ stand for themselves */
            }
        }
      else
        i++;
      if (k >= nlen || (guchar) name[k] != c)
        return FALSE;
      k++;
    }
  return i < len && k == nlen;
}

/* Offset of element `index` of the array at t[pos]; FALSE when absent. */
static gboolean
find_element (const guchar *t, gsize len, gsize pos, guint64 index, gsize *out)
{
  if (pos >= len || t[pos] != '[')
    return FALSE;
  gsize i = skip_ws (t, len, pos + 1);
  if (i >= len || t[i] == ']')
    return FALSE;
  for (guint64 k = 0;; k++)
    {
      if (k == index)
        {
          *out = i;
          return TRUE;
        }
      i = skip_ws (t, len, skip_value (t, len, i));
      if (i >= len || t[i] != ',')
        return FALSE;
      i = skip_ws (t, len, i + 1);
    }
}

/* Offset of the value of member `name` of the object at t[pos]; FALSE when absent. */
static gboolean
find_member (const guchar *t, gsize len, gsize pos, const char *name, gsize nlen, gsize *out)
{
  if (pos >= len || t[pos] != '{')
    return FALSE;
  gsize i = skip_ws (t, len, pos + 1);
  while (i < len && t[i] == '"')
    {
      gboolean match = key_equals (t, len, i, name, nlen);
      i = skip_ws (t, len, skip_string (t, len, i));
      if (i >= len || t[i] != ':')
        return FALSE;
      i = skip_ws (t, len, i + 1);
      if (match)
        {
          *out = i;
          return TRUE;
        }
      i = skip_ws (t, len, skip_value (t, len, i));
      if (i >= len || t[i] != ',')
        return FALSE;
      i = skip_ws (t, len, i + 1);
    }
  return FALSE;
}

gsize
pl_json_locate (const char *text, gsize len, const char *path)
{
  const guchar *t = (const guchar *) text;
  gsize pos = skip_ws (t, len, skip_bom (t, len));
  const char *p = path ? path : "";

  while (*p != '\0')
    {
      gsize next;
      if (*p == '.')
        p++;
      if (*p == '[')
        {
          guint64 index = 0;
          p++;
          while (g_ascii_isdigit (*p))
            {
              index = MIN (index * 10 + (guint64) (*p - '0'), (guint64) G_MAXUINT64 / 16);
              p++;
            }
          if (*p == ']')
            p++;
          if (!find_element (t, len, pos, index, &next))
            break;
        }
      else
        {
          const char *name = p;
          while (*p != '\0' && *p != '.' && *p != '[')
            p++;
          if (p == name)
            break;
          if (!find_member (t, len, pos, name, (gsize) (p - name), &next))
            break;
        }
      pos = next;
    }
  return MIN (pos, len);
}

gboolean
pl_json_check_depth (const char *text, gsize len, guint max_depth, gsize *offset)
{
  const guchar *t = (const guchar *) text;
  guint64 depth = 0;
  gsize i = 0;
  while (i < len)
    {
      guchar c = t[i];
      if (c == '"')
        {
          i = skip_string (t, len, i);
          continue;
        }
      if (c == '{' || c == '[')
        {
          if (++depth > max_depth)
            {
              *offset = i;
              return FALSE;
            }
        }
      else if ((c == '}' || c == ']') && depth > 0)
        depth--;
      i++;
    }
  return TRUE;
}

/* Scans the string at t[i] (an opening quote). Returns NULL and the offset
 * after it, or an error and its offset. */
static const char *
scan_string (const guchar *t, gsize len, gsize i, gsize *out)
{
  gsize j = i + 1;
  while (j < len && t[j] != '"')
    {
      if (t[j] != '\\')
        {
          j++;
          continue;
        }
      if (j + 1 >= len)
        break;
      guchar e = t[j + 1];
      if (strchr ("\"\\/bfnrt", e) != NULL && e != '\0')
        {
          j += 2;
          continue;
        }
      if (e != 'u')
        {
          *out = j;
          return "invalid escape sequence in a string";
        }
      /* \uXXXX, and a high surrogate must be followed by a low one. */
      int v = 0;
      for (guint h = 0; h < 4; h++)
        {
          int d = j + 2 + h < len ? hex_value (t[j + 2 + h]) : -1;
          if (d < 0)
            {
              *out = j;
              return "invalid \\u escape in a string";
            }
          v = v * 16 + d;
        }
      if (v >= 0xDC00 && v <= 0xDFFF)
        {
          *out = j;
          return "unpaired UTF-16 surrogate in a string";
        }
      if (v >= 0xD800 && v <= 0xDBFF)
        {
          int w = 0;
          gboolean ok = j + 11 < len && t[j + 6] == '\\' && t[j + 7] == 'u';
          for (guint h = 0; ok && h < 4; h++)
            {
              int d = hex_value (t[j + 8 + h]);
              ok = d >= 0;
              w = w * 16 + d;
            }
          if (!ok || w < 0xDC00 || w > 0xDFFF)
            {
              *out = j;
              return "unpaired UTF-16 surrogate in a string";
            }
          j += 6;
        }
      j += 6;
    }
  if (j >= len)
    {
      *out = len;
      return "unexpected end of the file inside a string";
    }
  *out = j + 1;
  return NULL;
}

/* Length strtod reads from the number at t[i], as cJSON copies it (at most 63 bytes). */
static gsize
scan_number (const guchar *t, gsize len, gsize i)
{
  char buf[64];
  gsize n = 0;
  while (i + n < len && n < sizeof buf - 1 && strchr ("0123456789+-.eE", t[i + n]) != NULL && t[i + n] != '\0')
    {
      buf[n] = (char) t[i + n];
      n++;
    }
  buf[n] = '\0';
  char *end;
  g_ascii_strtod (buf, &end);
  return (gsize) (end - buf);
}

typedef enum { WANT_VALUE, WANT_VALUE_OR_CLOSE, WANT_KEY, WANT_KEY_OR_CLOSE, WANT_COLON, WANT_COMMA_OR_CLOSE, WANT_NOTHING } Want;

const char *
pl_json_syntax_error (const char *text, gsize len, gsize *offset)
{
  const guchar *t = (const guchar *) text;
  guchar stack[PL_JSON_MAX_DEPTH];
  guint sp = 0;
  Want want = WANT_VALUE;
  gsize i = skip_bom (t, len);
  static const char *const literals[] = { "true", "false", "null" };

  for (;;)
    {
      i = skip_ws (t, len, i);
      *offset = i;
      if (i >= len)
        return want == WANT_NOTHING ? NULL : "unexpected end of the file (truncated, or a bracket is not closed)";
      guchar c = t[i];
      switch (want)
        {
        case WANT_NOTHING:
          return "unexpected data after the JSON value";
        case WANT_COLON:
          if (c != ':')
            return "expected ':' after the field name";
          i++;
          want = WANT_VALUE;
          continue;
        case WANT_COMMA_OR_CLOSE:
          if (c == ',')
            {
              i++;
              want = stack[sp - 1] == '{' ? WANT_KEY : WANT_VALUE;
              continue;
            }
          if (c != (stack[sp - 1] == '{' ? '}' : ']'))
            return stack[sp - 1] == '{' ? "expected ',' or '}'" : "expected ',' or ']'";
          sp--;
          i++;
          want = sp ? WANT_COMMA_OR_CLOSE : WANT_NOTHING;
          continue;
        case WANT_KEY_OR_CLOSE:
        case WANT_KEY:
          if (c == '}' && want == WANT_KEY_OR_CLOSE)
            {
              sp--;
              i++;
              want = sp ? WANT_COMMA_OR_CLOSE : WANT_NOTHING;
              continue;
            }
          if (c != '"')
            return "expected a field name in double quotes";
          {
            const char *err = scan_string (t, len, i, &i);
            if (err)
              {
                *offset = i;
                return err;
              }
          }
          want = WANT_COLON;
          continue;
        case WANT_VALUE_OR_CLOSE:
        case WANT_VALUE:
          if (c == ']' && want == WANT_VALUE_OR_CLOSE)
            {
              sp--;
              i++;
              want = sp ? WANT_COMMA_OR_CLOSE : WANT_NOTHING;
              continue;
            }
          if (c == '{' || c == '[')
            {
              if (sp == PL_JSON_MAX_DEPTH)
                return "nesting too deep";
              stack[sp++] = c;
              i++;
              want = c == '{' ? WANT_KEY_OR_CLOSE : WANT_VALUE_OR_CLOSE;
              continue;
            }
          if (c == '"')
            {
              const char *err = scan_string (t, len, i, &i);
              if (err)
                {
                  *offset = i;
                  return err;
                }
            }
          else if (c == '-' || (c >= '0' && c <= '9'))
            {
              gsize n = scan_number (t, len, i);
              if (n == 0)
                return "invalid number";
              i += n;
            }
          else
            {
              guint k = 0;
              while (k < G_N_ELEMENTS (literals) &&
                     !(len - i >= strlen (literals[k]) && memcmp (t + i, literals[k], strlen (literals[k])) == 0))
                k++;
              if (k == G_N_ELEMENTS (literals))
                return "expected a value (object, array, string, number, true, false or null)";
              i += strlen (literals[k]);
            }
          want = sp ? WANT_COMMA_OR_CLOSE : WANT_NOTHING;
          continue;
        }
    }
}

void
pl_json_line_column (const char *text, gsize len, gsize offset, guint *line, guint *column)
{
  const guchar *t = (const guchar *) text;
  gsize line_start = 0;
  guint l = 1, c = 1;
  offset = MIN (offset, len);
  for (gsize i = 0; i < offset; i++)
    if (t[i] == '\n')
      {
        l++;
        line_start = i + 1;
      }
  /* An invisible byte order mark takes no column. */
  if (line_start == 0)
    line_start = MIN (skip_bom (t, len), offset);
  for (gsize i = line_start; i < offset; i++)
    if ((t[i] & 0xC0) != 0x80)
      c++;
  *line = l;
  *column = c;
}

gsize
pl_json_path_prefix (const char *message)
{
  gsize n = 0;
  while (g_ascii_isalnum (message[n]) || message[n] == '_' || message[n] == '.' ||
         message[n] == '[' || message[n] == ']')
    n++;
  return n > 0 && message[n] == ':' && message[n + 1] == ' ' ? n : 0;
}
