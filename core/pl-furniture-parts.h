/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-furniture-parts.h: the materials, shared parts and per-group builders
 * behind pl-furniture.c's catalog table. Internal to the catalog.
 *
 * Conventions for every builder: metres; local frame with the footprint
 * centred on the origin, the base on z = 0 and +y the front (where a person
 * sits, stands or opens a drawer). Every part is a closed outward-wound
 * solid from pl-mesh.h, so the whole mesh is a union of closed solids. A
 * builder appends to t->mesh and ends with pl_furniture_finish(). */
#pragma once

#include "pl-furniture.h"

G_BEGIN_DECLS

/* Materials as diffuse RGBA reflectance. A compound literal, so a colour can
 * be passed where pl-mesh.h wants `const guint8 rgba[4]`. */
#define PL_RGB(r, g, b) ((const guint8[4]) { (r), (g), (b), 255 })

#define MAT_OAK          PL_RGB (176, 132, 84)
#define MAT_BEECH        PL_RGB (212, 178, 128)
#define MAT_WALNUT       PL_RGB (112, 76, 50)
#define MAT_LAMINATE     PL_RGB (224, 216, 198)   /* light desk and table tops */
#define MAT_MELAMINE     PL_RGB (236, 234, 228)   /* white carcasses */
#define MAT_STEEL        PL_RGB (150, 153, 158)
#define MAT_STEEL_PAINT  PL_RGB (196, 198, 196)   /* powder-coated office steel */
#define MAT_CHROME       PL_RGB (204, 206, 212)
#define MAT_ALUMINIUM    PL_RGB (182, 186, 192)
#define MAT_DARK_METAL   PL_RGB (62, 64, 70)
#define MAT_PLASTIC_BLK  PL_RGB (36, 36, 40)
#define MAT_PLASTIC_GREY PL_RGB (118, 120, 126)
#define MAT_PLASTIC_WHT  PL_RGB (226, 224, 216)
#define MAT_RUBBER       PL_RGB (28, 28, 30)
#define MAT_FABRIC_BLUE  PL_RGB (52, 78, 130)
#define MAT_FABRIC_GREY  PL_RGB (104, 108, 116)
#define MAT_FABRIC_RED   PL_RGB (150, 48, 44)
#define MAT_LINEN        PL_RGB (238, 236, 230)
#define MAT_DUVET        PL_RGB (110, 140, 172)
#define MAT_SCREEN       PL_RGB (16, 20, 28)
#define MAT_BOARD_WHITE  PL_RGB (246, 248, 250)
#define MAT_RESIN        PL_RGB (46, 50, 54)      /* epoxy lab worktop */
#define MAT_CONCRETE     PL_RGB (176, 174, 168)
#define MAT_TERRACOTTA   PL_RGB (178, 94, 62)
#define MAT_SOIL         PL_RGB (70, 50, 34)
#define MAT_STEM         PL_RGB (96, 80, 44)
#define MAT_LEAF         PL_RGB (62, 128, 50)
#define MAT_LEAF_DARK    PL_RGB (40, 96, 40)
#define MAT_SHADE        PL_RGB (236, 222, 190)
#define MAT_BULB         PL_RGB (255, 246, 220)
#define MAT_PAPER        PL_RGB (248, 248, 244)

/* Sets the metadata once the mesh is complete. First the mesh is slid in x
 * and y so its footprint box is centred on the origin (a few cm at most, for
 * the lopsided types; top surfaces are designed centred). Then half_extent
 * is the largest |x| and |y| of any vertex (so the centred footprint
 * contains the mesh) and height the largest z. The supporting top surface is
 * given by the builder (top_height 0 and zero half sizes when nothing can
 * rest on the type). */
void pl_furniture_finish (PlFurnitureType *t, double top_height, double top_hx, double top_hy);

/* Appends part rotated by `angle` radians about the line through pivot
 * parallel to x; a positive angle leans +z toward −y (a backrest reclining
 * on a chair that faces +y). */
void pl_furniture_append_pitched (PlMesh *m, const PlMesh *part, double angle, PlVec3 pivot);

/* A bar handle on a front face: `at` is its centre on the face plane
 * (y = at.y), it stands 3 cm proud toward +y; `length` along x, or along z
 * when vertical. Two stand-offs and a bar: 48 triangles. */
void pl_furniture_bar_handle (PlMesh *m, PlVec3 at, double length, gboolean vertical, const guint8 rgba[4]);

/* A leaf as a flat diamond bipyramid (8 triangles) from `base`, pointing at
 * heading `yaw` (about +z, from +x) and elevation `rise` (radians above the
 * horizontal), `length` long and `width` wide, 5 mm thick at its widest. */
void pl_furniture_leaf (PlMesh *m, PlVec3 base, double yaw, double rise, double length, double width,
                        const guint8 rgba[4]);

/* A small deterministic generator for variations (book sizes, colours), so
 * two catalogs are identical: a 32-bit LCG with an explicit state. */
typedef struct { guint32 s; } PlFurnitureRand;
double pl_furniture_rand (PlFurnitureRand *r);   /* uniform in [0, 1) */

/* Builders by group (pl-furniture-office.c, -home.c, -fixtures.c). */
void pl_furniture_build_desk           (PlFurnitureType *t);
void pl_furniture_build_office_chair   (PlFurnitureType *t);
void pl_furniture_build_chair          (PlFurnitureType *t);
void pl_furniture_build_table          (PlFurnitureType *t);
void pl_furniture_build_computer       (PlFurnitureType *t);
void pl_furniture_build_printer        (PlFurnitureType *t);
void pl_furniture_build_whiteboard     (PlFurnitureType *t);
void pl_furniture_build_filing_cabinet (PlFurnitureType *t);

void pl_furniture_build_sofa           (PlFurnitureType *t);
void pl_furniture_build_armchair       (PlFurnitureType *t);
void pl_furniture_build_coffee_table   (PlFurnitureType *t);
void pl_furniture_build_bed            (PlFurnitureType *t);
void pl_furniture_build_plant          (PlFurnitureType *t);
void pl_furniture_build_floor_lamp     (PlFurnitureType *t);
void pl_furniture_build_desk_lamp      (PlFurnitureType *t);
void pl_furniture_build_coat_rack      (PlFurnitureType *t);
void pl_furniture_build_bin            (PlFurnitureType *t);

void pl_furniture_build_bookshelf      (PlFurnitureType *t);
void pl_furniture_build_locker         (PlFurnitureType *t);
void pl_furniture_build_cabinet        (PlFurnitureType *t);
void pl_furniture_build_lab_bench      (PlFurnitureType *t);
void pl_furniture_build_staircase      (PlFurnitureType *t);

G_END_DECLS
