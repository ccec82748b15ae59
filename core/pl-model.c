/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-model.c: building the 3D model of a scene — the orchestration, floors
 * and ceilings, door leaves, objects, per-triangle data, and the cheap
 * in-place updates for moved objects and swung doors. Walls are in
 * pl-model-walls.c, door leaves in pl-model-doors.c, the builder's uniform
 * grid in pl-model-grid.c. */
#define G_LOG_DOMAIN "pl-model"
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

#include "pl-model-private.h"
#include "pl-catalog.h"

static const guint8 floor_rgba[4] = { 176, 160, 138, 255 };
static const guint8 ceiling_rgba[4] = { 240, 240, 236, 255 };

/* ---- builder set-up ---------------------------------------------------- */

static void
builder_init (PlModelBuilder *b, const PlScene *s)
{
  memset (b, 0, sizeof *b);
  b->scene = s;
  guint ns = s->storeys.n, nc = s->cells.n, nw = s->walls.n;
  PlBox2 *boxes = g_new (PlBox2, MAX (MAX (nc, nw), 1u));
  gboolean *keep = g_new (gboolean, MAX (MAX (nc, nw), 1u));

  b->cell_grids = g_new0 (PlModelGrid, MAX (ns, 1u));
  for (guint i = 0; i < nc; i++)
    boxes[i] = s->cells.v[i].bounds;
  for (guint st = 0; st < ns; st++)
    {
      for (guint i = 0; i < nc; i++)
        keep[i] = s->cells.v[i].storey == st;
      _pl_model_grid_init (&b->cell_grids[st], boxes, keep, nc);
    }

  b->wall_grids = g_new0 (PlModelGrid, MAX (ns, 1u));
  for (guint i = 0; i < nw; i++)
    {
      const PlWall *w = &s->walls.v[i];
      double t = MAX (w->thickness, 0) / 2;
      boxes[i] = pl_box2_empty ();
      pl_box2_add (&boxes[i], pl_vec2 (MIN (w->a.x, w->b.x) - t, MIN (w->a.y, w->b.y) - t));
      pl_box2_add (&boxes[i], pl_vec2 (MAX (w->a.x, w->b.x) + t, MAX (w->a.y, w->b.y) + t));
    }
  for (guint st = 0; st < ns; st++)
    {
      for (guint i = 0; i < nw; i++)
        keep[i] = s->walls.v[i].storey == st;
      _pl_model_grid_init (&b->wall_grids[st], boxes, keep, nw);
    }
  g_free (boxes);
  g_free (keep);

  /* Openings per wall, sorted by offset (then index, so ties are stable). */
  b->wall_open_start = g_new0 (guint, nw + 1);
  for (guint i = 0; i < s->openings.n; i++)
    if (s->openings.v[i].wall < nw)
      b->wall_open_start[s->openings.v[i].wall + 1]++;
  for (guint w = 0; w < nw; w++)
    b->wall_open_start[w + 1] += b->wall_open_start[w];
  b->wall_open = g_new (guint, MAX (b->wall_open_start[nw], 1u));
  guint *fill = g_memdup2 (b->wall_open_start, (nw + 1) * sizeof (guint));
  for (guint i = 0; i < s->openings.n; i++)
    {
      guint w = s->openings.v[i].wall;
      if (w >= nw)
        continue;
      /* Insertion keeps the wall's list sorted; walls hold few openings. */
      guint k = fill[w]++;
      while (k > b->wall_open_start[w] && s->openings.v[b->wall_open[k - 1]].offset > s->openings.v[i].offset)
        {
          b->wall_open[k] = b->wall_open[k - 1];
          k--;
        }
      b->wall_open[k] = i;
    }
  g_free (fill);

  b->cell_stamp = g_new0 (guint, MAX (nc, 1u));
  b->wall_stamp = g_new0 (guint, MAX (nw, 1u));
}

static void
builder_clear (PlModelBuilder *b)
{
  for (guint st = 0; st < b->scene->storeys.n; st++)
    {
      _pl_model_grid_clear (&b->cell_grids[st]);
      _pl_model_grid_clear (&b->wall_grids[st]);
    }
  g_free (b->cell_grids);
  g_free (b->wall_grids);
  g_free (b->wall_open_start);
  g_free (b->wall_open);
  g_free (b->cell_stamp);
  g_free (b->wall_stamp);
  g_free (b->clip_a);
  g_free (b->clip_b);
  PL_ARRAY_CLEAR (b->candidates);
  PL_ARRAY_CLEAR (b->pieces);
  PL_ARRAY_CLEAR (b->pool);
}

/* ---- emission ---------------------------------------------------------- */

/* Appends the convex polygon p[0..n) (counter-clockwise seen from `normal`)
 * as a triangle fan with its own vertices. */
static void
add_fan (PlMesh *m, const PlVec3 *p, guint n, PlVec3 normal, const guint8 rgba[4])
{
  guint32 base = m->vertices.n;
  for (guint i = 0; i < n; i++)
    {
      PlVertex *v = PL_ARRAY_PUSH (m->vertices);
      v->position[0] = (float) p[i].x;
      v->position[1] = (float) p[i].y;
      v->position[2] = (float) p[i].z;
      v->normal[0] = (float) normal.x;
      v->normal[1] = (float) normal.y;
      v->normal[2] = (float) normal.z;
      memcpy (v->color, rgba, 4);
    }
  for (guint i = 1; i + 1 < n; i++)
    {
      PL_ARRAY_APPEND (m->indices, base);
      PL_ARRAY_APPEND (m->indices, base + i);
      PL_ARRAY_APPEND (m->indices, base + i + 1);
    }
}

/* Floor (facing up) or ceiling (facing down) of a cell: its polygon at z,
 * reversed for the ceiling so it is counter-clockwise seen from below. */
static void
add_cap (PlMesh *m, const PlCell *c, double z, gboolean ceiling)
{
  guint n = c->polygon.n;
  guint32 base = m->vertices.n;
  const guint8 *rgba = ceiling ? ceiling_rgba : floor_rgba;
  for (guint i = 0; i < n; i++)
    {
      PlVec2 q = c->polygon.v[ceiling ? n - 1 - i : i];
      PlVertex *v = PL_ARRAY_PUSH (m->vertices);
      v->position[0] = (float) q.x;
      v->position[1] = (float) q.y;
      v->position[2] = (float) z;
      v->normal[2] = ceiling ? -1.0f : 1.0f;
      memcpy (v->color, rgba, 4);
    }
  for (guint i = 1; i + 1 < n; i++)
    {
      PL_ARRAY_APPEND (m->indices, base);
      PL_ARRAY_APPEND (m->indices, base + i);
      PL_ARRAY_APPEND (m->indices, base + i + 1);
    }
}

static void
add_object (PlMesh *m, const PlScene *s, guint object)
{
  const PlObject *o = &s->objects.v[object];
  if (o->type >= pl_catalog_n_types (s->catalog))
    return;
  const PlFurnitureType *t = pl_catalog_get (s->catalog, o->type);
  pl_mesh_append_transformed (m, &t->mesh, o->scale, o->yaw, o->position);
}

/* Unit face normals of triangles [first, first+count) from their positions;
 * a degenerate triangle takes its first vertex's normal. */
static void
compute_tri_normals (PlModel *m, guint first, guint count)
{
  const PlVertex *v = m->mesh.vertices.v;
  const guint32 *idx = m->mesh.indices.v;
  for (guint t = first; t < first + count; t++)
    {
      const float *p0 = v[idx[3 * t]].position, *p1 = v[idx[3 * t + 1]].position, *p2 = v[idx[3 * t + 2]].position;
      PlVec3 e1 = pl_vec3 (p1[0] - (double) p0[0], p1[1] - (double) p0[1], p1[2] - (double) p0[2]);
      PlVec3 e2 = pl_vec3 (p2[0] - (double) p0[0], p2[1] - (double) p0[1], p2[2] - (double) p0[2]);
      PlVec3 nn = pl_vec3_cross (e1, e2);
      double l = sqrt (pl_vec3_dot (nn, nn));
      if (l > 0)
        nn = pl_vec3_scale (nn, 1.0 / l);
      else
        nn = pl_vec3 (v[idx[3 * t]].normal[0], v[idx[3 * t]].normal[1], v[idx[3 * t]].normal[2]);
      m->tri_normals[3 * t] = (float) nn.x;
      m->tri_normals[3 * t + 1] = (float) nn.y;
      m->tri_normals[3 * t + 2] = (float) nn.z;
    }
}

static void
set_owners (PlModel *m, PlRange r, PlOwnerKind kind, guint index)
{
  for (guint t = r.first; t < r.first + r.count; t++)
    {
      m->owners[t].kind = kind;
      m->owners[t].index = index;
    }
}

static void
range_begin (PlRange *tris, PlRange *verts, const PlMesh *m)
{
  tris->first = pl_mesh_n_triangles (m);
  verts->first = m->vertices.n;
}

/* Closes a block: its ranges, and its triangles' owners and normals, done
 * while its vertices are still in cache. */
static void
range_end (PlModel *m, PlRange *tris, PlRange *verts, PlOwnerKind kind, guint index)
{
  tris->count = pl_mesh_n_triangles (&m->mesh) - tris->first;
  verts->count = m->mesh.vertices.n - verts->first;
  set_owners (m, *tris, kind, index);
  compute_tri_normals (m, tris->first, tris->count);
}

/* Allocates an array for the model. The model of a big scene is hundreds of
 * MB written once, and on virtual machines the first-touch page faults then
 * cost more than the build itself; an array of a megabyte or more is
 * therefore placed on 2 MiB boundaries, padded to whole 2 MiB, and offered
 * transparent huge pages (where the system has them), which cuts the faults
 * by 512. Freed with g_free. */
static gpointer
big_alloc (gsize n, gsize size)
{
  if (size != 0 && n > G_MAXSIZE / size)
    g_error ("pl_model_build: array of %" G_GSIZE_FORMAT " × %" G_GSIZE_FORMAT " bytes is too large", n, size);
  gsize bytes = MAX (n * size, 1);
#if defined(MADV_HUGEPAGE)
  const gsize huge = 2 << 20;
  if (bytes >= (1 << 20))
    {
      gsize padded = (bytes + huge - 1) & ~(huge - 1);
      void *p = NULL;
      if (posix_memalign (&p, huge, padded) == 0)
        {
          madvise (p, padded, MADV_HUGEPAGE);
          return p;
        }
    }
#endif
  return g_malloc (bytes);
}

/* Sizes the mesh once for everything that follows, so no block moves, and
 * returns the number of triangles reserved (an upper bound). */
static gsize
reserve_mesh (PlMesh *m, const PlScene *s, const PlModelBuilder *b)
{
  gsize nv = b->pool.n, nt = 0;
  for (guint i = 0; i < b->pieces.n; i++)
    nt += b->pieces.v[i].n - 2;
  for (guint c = 0; c < s->cells.n; c++)
    {
      nv += 2 * s->cells.v[c].polygon.n;
      nt += 2 * (s->cells.v[c].polygon.n - MIN (s->cells.v[c].polygon.n, 2u));
    }
  for (guint i = 0; i < s->openings.n; i++)
    if (s->openings.v[i].kind == PL_OPENING_DOOR)
      nv += 7 * 24, nt += 7 * 12;
  guint n_types = pl_catalog_n_types (s->catalog);
  for (guint i = 0; i < s->objects.n; i++)
    if (s->objects.v[i].type < n_types)
      {
        const PlMesh *tm = &pl_catalog_get (s->catalog, s->objects.v[i].type)->mesh;
        nv += tm->vertices.n;
        nt += pl_mesh_n_triangles (tm);
      }
  if (nv > G_MAXUINT32 || 3 * nt > G_MAXUINT32)
    g_error ("pl_model_build: scene too large for 32-bit indices (%" G_GSIZE_FORMAT " vertices)", nv);
  g_free (m->vertices.v);
  g_free (m->indices.v);
  m->vertices.v = big_alloc (nv, sizeof (PlVertex));
  m->vertices.cap = (guint) MAX (nv, 1);
  m->vertices.n = 0;
  m->indices.v = big_alloc (3 * nt, sizeof (guint32));
  m->indices.cap = (guint) MAX (3 * nt, 1);
  m->indices.n = 0;
  return nt;
}

/* Builds the model of a finished scene (pl_scene_finish() called; the scene
 * is only read). Returns a new model owned by the caller (pl_model_free()),
 * never NULL for a non-NULL scene. Architecture is grouped per cell in cell
 * order, then door leaves per opening, then objects per object; the output
 * depends on nothing but the scene, so the same scene always gives the same
 * bytes. Geometry decisions (which side of a cell edge a vertex lies on) are
 * exact; see pl-model-walls.c for the one rounding tolerance. */
PlModel *
pl_model_build (const PlScene *s)
{
  g_return_val_if_fail (s != NULL, NULL);
  PlModel *m = g_new0 (PlModel, 1);
  m->n_cells = s->cells.n;
  m->n_openings = s->openings.n;
  m->n_objects = s->objects.n;
  m->cell_tris = g_new0 (PlRange, MAX (m->n_cells, 1u));
  m->cell_verts = g_new0 (PlRange, MAX (m->n_cells, 1u));
  m->door_tris = g_new0 (PlRange, MAX (m->n_openings, 1u));
  m->door_verts = g_new0 (PlRange, MAX (m->n_openings, 1u));
  m->object_tris = g_new0 (PlRange, MAX (m->n_objects, 1u));
  m->object_verts = g_new0 (PlRange, MAX (m->n_objects, 1u));
  m->cell_blocks = g_new (PlBox3, MAX (m->n_cells, 1u));

  PlModelBuilder b;
  builder_init (&b, s);
  for (guint w = 0; w < s->walls.n; w++)
    _pl_model_add_wall (&b, w);
  gsize nt_max = reserve_mesh (&m->mesh, s, &b);
  m->owners = big_alloc (nt_max, sizeof (PlTriOwner));
  m->tri_normals = big_alloc (3 * nt_max, sizeof (float));

  /* Group the pieces by cell, keeping generation order within a cell
   * (a stable counting sort), so the output never depends on anything but
   * the scene. */
  guint nc = s->cells.n;
  guint *start = g_new0 (guint, nc + 1);
  for (guint i = 0; i < b.pieces.n; i++)
    start[b.pieces.v[i].cell + 1]++;
  for (guint c = 0; c < nc; c++)
    start[c + 1] += start[c];
  guint *order = g_new (guint, MAX (b.pieces.n, 1u));
  guint *fill = g_memdup2 (start, (nc + 1) * sizeof (guint));
  for (guint i = 0; i < b.pieces.n; i++)
    order[fill[b.pieces.v[i].cell]++] = i;
  g_free (fill);

  for (guint c = 0; c < nc; c++)
    {
      const PlCell *cell = &s->cells.v[c];
      range_begin (&m->cell_tris[c], &m->cell_verts[c], &m->mesh);
      for (guint k = start[c]; k < start[c + 1]; k++)
        {
          const PlModelPiece *p = &b.pieces.v[order[k]];
          add_fan (&m->mesh, &b.pool.v[p->first], p->n, p->normal, p->rgba);
        }
      gboolean ok = cell->storey < s->storeys.n && cell->polygon.n >= 3;
      double zf = ok ? pl_scene_floor_z (s, cell->storey) : 0;
      double zc = ok ? pl_scene_ceiling_z (s, cell->storey) : 0;
      if (ok && cell->has_floor)
        add_cap (&m->mesh, cell, zf, FALSE);
      if (ok && cell->has_ceiling)
        add_cap (&m->mesh, cell, zc, TRUE);
      range_end (m, &m->cell_tris[c], &m->cell_verts[c], PL_OWNER_CELL, c);
      m->cell_blocks[c].min = pl_vec3 (cell->bounds.min.x, cell->bounds.min.y, zf);
      m->cell_blocks[c].max = pl_vec3 (cell->bounds.max.x, cell->bounds.max.y,
                                       ok ? _pl_model_cell_top (s, cell) : 0);
    }
  g_free (start);
  g_free (order);
  builder_clear (&b);
  m->n_arch_triangles = pl_mesh_n_triangles (&m->mesh);

  for (guint i = 0; i < s->openings.n; i++)
    {
      range_begin (&m->door_tris[i], &m->door_verts[i], &m->mesh);
      _pl_model_add_door_leaf (&m->mesh, s, i);
      range_end (m, &m->door_tris[i], &m->door_verts[i], PL_OWNER_DOOR, i);
    }
  m->n_door_triangles = pl_mesh_n_triangles (&m->mesh) - m->n_arch_triangles;

  for (guint i = 0; i < s->objects.n; i++)
    {
      range_begin (&m->object_tris[i], &m->object_verts[i], &m->mesh);
      add_object (&m->mesh, s, i);
      range_end (m, &m->object_tris[i], &m->object_verts[i], PL_OWNER_OBJECT, i);
    }
  guint nt = pl_mesh_n_triangles (&m->mesh);
  m->n_object_triangles = nt - m->n_arch_triangles - m->n_door_triangles;
  return m;
}

void
pl_model_free (PlModel *m)
{
  if (m == NULL)
    return;
  pl_mesh_clear (&m->mesh);
  g_free (m->owners);
  g_free (m->tri_normals);
  g_free (m->cell_tris);
  g_free (m->door_tris);
  g_free (m->object_tris);
  g_free (m->cell_verts);
  g_free (m->door_verts);
  g_free (m->object_verts);
  g_free (m->cell_blocks);
  g_free (m);
}

/* Copies a freshly built block over its place in the model: the block must
 * have the same vertex and triangle counts (same object type, same opening),
 * otherwise the model is left as it was and FALSE returned. Indices are
 * copied too, since a mirrored scale reverses triangle winding. */
static gboolean
replace_block (PlModel *m, PlRange tris, PlRange verts, const PlMesh *fresh)
{
  if (fresh->vertices.n != verts.count || pl_mesh_n_triangles (fresh) != tris.count)
    return FALSE;
  if (verts.count == 0)
    return TRUE;
  memcpy (&m->mesh.vertices.v[verts.first], fresh->vertices.v, verts.count * sizeof (PlVertex));
  guint32 *dst = &m->mesh.indices.v[3 * tris.first];
  for (guint i = 0; i < 3 * tris.count; i++)
    dst[i] = verts.first + fresh->indices.v[i];
  compute_tri_normals (m, tris.first, tris.count);
  return TRUE;
}

/* Rewrites object `object`'s vertices, indices and triangle normals in place
 * from its current transform. The object must keep the type the model was
 * built with (same vertex and triangle counts); otherwise a critical is
 * raised, the model is left untouched and must be rebuilt. */
void
pl_model_update_object (PlModel *m, const PlScene *s, guint object)
{
  g_return_if_fail (m != NULL && s != NULL);
  g_return_if_fail (object < m->n_objects && object < s->objects.n);
  PlMesh fresh = { 0 };
  add_object (&fresh, s, object);
  if (!replace_block (m, m->object_tris[object], m->object_verts[object], &fresh))
    g_critical ("pl_model_update_object: object %u changed its mesh size; rebuild the model", object);
  pl_mesh_clear (&fresh);
}

/* Rewrites the leaf of door `opening` for its current open state (the leaf's
 * counts never depend on the state). For a window, which has no leaf, this
 * does nothing. */
void
pl_model_update_door (PlModel *m, const PlScene *s, guint opening)
{
  g_return_if_fail (m != NULL && s != NULL);
  g_return_if_fail (opening < m->n_openings && opening < s->openings.n);
  PlMesh fresh = { 0 };
  _pl_model_add_door_leaf (&fresh, s, opening);
  if (!replace_block (m, m->door_tris[opening], m->door_verts[opening], &fresh))
    g_critical ("pl_model_update_door: opening %u changed kind; rebuild the model", opening);
  pl_mesh_clear (&fresh);
}
