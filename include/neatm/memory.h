/* What the library does when memory runs out. It never prints and never calls abort() or
 * exit(): it calls the caller's hook, as Box2D calls the function b2SetAssertFcn sets. */
#ifndef NEATM_MEMORY_H
#define NEATM_MEMORY_H

#include "neatm/export.h"

#include <stddef.h>

/* Called with the size the library asked for (0 when a stream of its own could not be
 * opened) and the ctx it was set with. It must not return: it may exit, longjmp out of the
 * call into the library (whose state is then undefined but for what it owns freed by the
 * caller's own means), or abort. The library cannot go on without the memory: if the hook
 * returns, or none is set, it ends the process with a trap (__builtin_trap: SIGILL, a core
 * dump where they are enabled), its last resort, silently. `neatm` sets a hook that names
 * the size and exits with status 5. */
typedef void (*neatm_out_of_memory_fn)(void *ctx, size_t size);
/* Set the hook (NULL: none). Set it before any thread calls into the library. */
NEATM_API void neatm_set_out_of_memory(neatm_out_of_memory_fn fn, void *ctx);

#endif
