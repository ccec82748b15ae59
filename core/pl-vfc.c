/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-vfc"
#include "config.h"

#include "pl-vfc.h"
#include "pl-cull-private.h"

gboolean
pl_vfc_object_box (const PlWedge *wedge, const PlObject *object)
{
  return pl_wedge_meets_polygon (wedge, object->footprint, 4);
}

gboolean
pl_vfc_object_circle (const PlWedge *wedge, const PlObject *object)
{
  return pl_wedge_meets_circle (wedge, object->center, object->radius);
}

gboolean
pl_vfc_object_aabb (const PlWedge *wedge, const PlObject *object)
{
  PlBox2 b = { { object->box.min.x, object->box.min.y }, { object->box.max.x, object->box.max.y } };
  return pl_wedge_meets_box (wedge, &b);
}

gboolean
pl_vfc_cell (const PlWedge *wedge, const PlCell *cell)
{
  return pl_wedge_meets_polygon (wedge, cell->polygon.v, cell->polygon.n);
}

/* A door leaf is drawn with either cell it stands between. */
static void
doors_from_cells (PlCuller *c, PlVisibleSet *out)
{
  const PlScene *s = c->scene;
  for (guint o = 0; o < s->openings.n; o++)
    {
      if (s->openings.v[o].kind != PL_OPENING_DOOR)
        continue;
      for (guint k = 0; k < 2; k++)
        {
          guint cell = c->door_cells[2 * o + k];
          if (cell < s->cells.n && pl_bitset_get (&out->cells, cell))
            {
              pl_bitset_set (&out->doors, o);
              out->stats.triangles_drawn += _pl_culler_door_tris (c, o);
              break;
            }
        }
    }
}

static inline void
accept_cell (PlCuller *c, PlVisibleSet *out, guint cell)
{
  pl_bitset_set (&out->cells, cell);
  out->stats.triangles_drawn += _pl_culler_cell_tris (c, cell);
}

static inline void
test_object (PlCuller *c, PlCullMethod method, const PlWedge *wedge, PlVisibleSet *out, guint o)
{
  const PlObject *ob = &c->scene->objects.v[o];
  gboolean in = method == PL_CULL_VFC_CIRCLE ? pl_vfc_object_circle (wedge, ob)
                                             : pl_vfc_object_box (wedge, ob);
  out->stats.objects_tested++;
  if (in)
    {
      pl_bitset_set (&out->objects, o);
      out->stats.objects_accepted++;
      out->stats.triangles_drawn += _pl_culler_object_tris (c, o);
    }
}

/* none: everything; vfc-box / vfc-circle: every cell whose polygon meets the
 * wedge, every object whose bound does, on every storey (the frustum is not
 * limited to the eye's storey). Stats count every cell and object tested. */
void
_pl_vfc_run (PlCuller *c, PlCullMethod method, const PlWedge *wedge, PlVisibleSet *out)
{
  const PlScene *s = c->scene;
  if (method == PL_CULL_NONE)
    {
      for (guint i = 0; i < s->cells.n; i++)
        accept_cell (c, out, i);
      for (guint o = 0; o < s->objects.n; o++)
        {
          pl_bitset_set (&out->objects, o);
          out->stats.triangles_drawn += _pl_culler_object_tris (c, o);
        }
      out->stats.objects_accepted = s->objects.n;
      doors_from_cells (c, out);
      /* Doors that stand in no cell are still part of "everything". */
      for (guint o = 0; o < s->openings.n; o++)
        if (s->openings.v[o].kind == PL_OPENING_DOOR && !pl_bitset_get (&out->doors, o))
          {
            pl_bitset_set (&out->doors, o);
            out->stats.triangles_drawn += _pl_culler_door_tris (c, o);
          }
      return;
    }
  for (guint i = 0; i < s->cells.n; i++)
    {
      out->stats.cells_visited++;
      if (pl_vfc_cell (wedge, &s->cells.v[i]))
        accept_cell (c, out, i);
    }
  for (guint o = 0; o < s->objects.n; o++)
    test_object (c, method, wedge, out, o);
  doors_from_cells (c, out);
}

/* pvs+vfc: the union of the PVS of every start cell of the view (those
 * containing the eye, and those beside a wall the eye stands in, on every
 * storey), then the box test. The eye's own cells always pass it.
 * Objects added after the PVS was computed (indices beyond its bitset) are
 * unknown to it and get the VFC test alone, which keeps the method
 * conservative on a stale PVS. */
void
_pl_vfc_run_pvs (PlCuller *c, const PlWedge *wedge, const guint *eye_cells, guint n,
                 PlVisibleSet *out)
{
  const PlScene *s = c->scene;
  _pl_culler_next_stamp (c);
  for (guint e = 0; e < n; e++)
    {
      guint i = eye_cells[e];
      if (c->cell_stamp[i] == c->stamp)
        continue;
      c->cell_stamp[i] = c->stamp;
      out->stats.cells_visited++;
      if (pl_vfc_cell (wedge, &s->cells.v[i]))
        accept_cell (c, out, i);
    }
  guint known_objects = s->objects.n;
  for (guint e = 0; e < n; e++)
    {
      const PlBitset *pc = pl_pvs_cells (c->pvs, eye_cells[e]);
      const PlBitset *po = pl_pvs_objects (c->pvs, eye_cells[e]);
      if (pc == NULL || po == NULL)
        {
          /* No data for this cell: plain VFC is the conservative answer. */
          pl_visible_set_reset (out);
          _pl_vfc_run (c, PL_CULL_VFC_BOX, wedge, out);
          out->method = PL_CULL_VFC_BOX;
          return;
        }
      for (guint i = pl_bitset_next_set (pc, 0); i < pc->n_bits && i < s->cells.n;
           i = pl_bitset_next_set (pc, i + 1))
        {
          if (c->cell_stamp[i] == c->stamp)
            continue;
          c->cell_stamp[i] = c->stamp;
          out->stats.cells_visited++;
          if (pl_vfc_cell (wedge, &s->cells.v[i]))
            accept_cell (c, out, i);
        }
      for (guint o = pl_bitset_next_set (po, 0); o < po->n_bits && o < s->objects.n;
           o = pl_bitset_next_set (po, o + 1))
        {
          if (c->obj_stamp[o] == c->stamp)
            continue;
          c->obj_stamp[o] = c->stamp;
          test_object (c, PL_CULL_VFC_BOX, wedge, out, o);
        }
      known_objects = MIN (known_objects, po->n_bits);
    }
  for (guint o = known_objects; o < s->objects.n; o++)
    if (c->obj_stamp[o] != c->stamp)
      {
        c->obj_stamp[o] = c->stamp;
        test_object (c, PL_CULL_VFC_BOX, wedge, out, o);
      }
  doors_from_cells (c, out);
}
