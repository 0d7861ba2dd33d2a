/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Test oracle: what Debian's lib3ds 1.3 reads from a .3ds file, as tab-separated lines
   (materials with their texture, meshes with their point, texel and face counts, and the
   faces per material of each mesh). Exit 1 when lib3ds refuses the file. Run only by the
   tests, in a subprocess with a timeout (lib3ds hangs or crashes on some damaged files). */
#include <lib3ds/file.h>
#include <lib3ds/material.h>
#include <lib3ds/mesh.h>
#include <stdio.h>
#include <string.h>

int main(int argc, char** argv) {
  Lib3dsFile* file;
  Lib3dsMaterial* m;
  Lib3dsMesh* mesh;
  unsigned count = 0;
  if (argc != 2) {
    fprintf(stderr, "usage: lib3ds_oracle FILE.3ds\n");
    return 2;
  }
  file = lib3ds_file_load(argv[1]);
  if (file == NULL) {
    fprintf(stderr, "lib3ds could not load %s\n", argv[1]);
    return 1;
  }
  for (m = file->materials; m != NULL; m = m->next) ++count;
  printf("materials\t%u\n", count);
  for (m = file->materials; m != NULL; m = m->next)
    printf("material\t%s\t%s\n", m->name, m->texture1_map.name);
  count = 0;
  for (mesh = file->meshes; mesh != NULL; mesh = mesh->next) ++count;
  printf("meshes\t%u\n", count);
  for (mesh = file->meshes; mesh != NULL; mesh = mesh->next) {
    Lib3dsDword i;
    printf("mesh\t%s\t%lu\t%lu\t%lu\n", mesh->name, (unsigned long)mesh->points,
           (unsigned long)mesh->texels, (unsigned long)mesh->faces);
    /* Faces per material name, in order of first use (up to 256 names per mesh). */
    {
      const char* names[256];
      unsigned long counts[256];
      unsigned used = 0, k;
      for (i = 0; i < mesh->faces; ++i) {
        for (k = 0; k < used; ++k)
          if (strcmp(names[k], mesh->faceL[i].material) == 0) break;
        if (k == used) {
          if (used == 256) continue;
          names[used] = mesh->faceL[i].material;
          counts[used++] = 0;
        }
        ++counts[k];
      }
      for (k = 0; k < used; ++k) printf("group\t%s\t%s\t%lu\n", mesh->name, names[k], counts[k]);
    }
  }
  lib3ds_file_free(file);
  return 0;
}
