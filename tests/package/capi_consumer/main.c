/* capi_consumer PACK: reads a pack and infers its textures at 16 × 16 through the C API. */
#include "noc/capi/noc_c.h"

#include <stdio.h>
#include <string.h>

int main(int argc, char** argv) {
    noc_pack* pack = NULL;
    noc_context* ctx = NULL;
    noc_pack_info info;
    float* texels = NULL;
    size_t count = 0;
    if (argc != 2) return 2;
    if (strcmp(noc_version(), NOC_VERSION_STRING) != 0) {
        fprintf(stderr, "library %s, headers %s\n", noc_version(), NOC_VERSION_STRING);
        return 1;
    }
    if (noc_pack_open(argv[1], &pack) != NOC_OK || noc_pack_get_info(pack, &info) != NOC_OK ||
        noc_context_create(NULL, &ctx) != NOC_OK ||
        noc_infer_alloc(ctx, pack, 16, &texels, &count) != NOC_OK) {
        fprintf(stderr, "capi_consumer: %s\n", noc_last_error());
        return 1;
    }
    printf("noc %s: %zu glyphs, %zu texels inferred\n", noc_version(), info.glyph_count, count);
    noc_free(texels);
    noc_context_destroy(ctx);
    noc_pack_destroy(pack);
    return count == info.glyph_count * 16 * 16 ? 0 : 1;
}
