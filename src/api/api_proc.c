/* api_proc.c - name-to-function lookup for OSMesaGetProcAddress and glXGetProcAddress[ARB]. */
#include "proc_table.h"

#include <string.h>

/* Binary search in the generated table (sorted by strcmp): about 9 comparisons for its ~550
 * names, no allocation, and no dynamic-linker query, so a static link works as well. */
sgl_proc sgl_proc_lookup(const char *name)
{
    if (!name)
        return NULL;
    size_t lo = 0, hi = sgl_proc_table_size;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        int c = strcmp(name, sgl_proc_table[mid].name);
        if (c == 0)
            return sgl_proc_table[mid].proc;
        if (c < 0)
            hi = mid;
        else
            lo = mid + 1;
    }
    return NULL;
}

GLAPI sgl_proc GLAPIENTRY glXGetProcAddressARB(const GLubyte *procName)
{
    return sgl_proc_lookup((const char *)procName);
}

GLAPI sgl_proc GLAPIENTRY glXGetProcAddress(const GLubyte *procName)
{
    return sgl_proc_lookup((const char *)procName);
}
