/* noc::capi from C: renders a word from the pack on the default device, as gray bytes. */
#include "noc/capi/noc_c.h"

#include <stdio.h>
#include <stdlib.h>

int main(int argc, char** argv) {
    noc_pack* pack = NULL;
    noc_context* ctx = NULL;
    noc_renderer* renderer = NULL;
    unsigned char* pixels = NULL;
    int width = 0, height = 0;
    size_t i, inked = 0;
    if (argc != 4) return 2;
    if (noc_pack_open(argv[1], &pack) != NOC_OK || noc_context_create(NULL, &ctx) != NOC_OK ||
        noc_renderer_create(ctx, pack, argv[2], &renderer) != NOC_OK ||
        noc_render_text(renderer, "abc", 32, NULL, NOC_PIXELS_GRAY8, NULL, 0, &width, &height) !=
            NOC_OK) {
        fprintf(stderr, "use_capi: %s\n", noc_last_error());
        return 1;
    }
    pixels = malloc((size_t)width * (size_t)height);
    if (!pixels || noc_render_text(renderer, "abc", 32, NULL, NOC_PIXELS_GRAY8, pixels,
                                   (size_t)width * (size_t)height, &width, &height) != NOC_OK) {
        fprintf(stderr, "use_capi: %s\n", noc_last_error());
        return 1;
    }
    for (i = 0; i < (size_t)width * (size_t)height; ++i)
        inked += pixels[i] > 128;
    printf("capi: rendered %d x %d, %zu pixels inked\n", width, height, inked);
    free(pixels);
    noc_renderer_destroy(renderer);
    noc_context_destroy(ctx);
    noc_pack_destroy(pack);
    return inked > 20 ? 0 : 1;
}
