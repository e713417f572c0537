/* NEATM_API marks what libneatm.so exports: the library is built with hidden visibility, so
 * every other function stays inside it. */
#ifndef NEATM_EXPORT_H
#define NEATM_EXPORT_H

#if defined(__GNUC__) || defined(__clang__)
#define NEATM_API __attribute__((visibility("default")))
#else
#define NEATM_API
#endif

#endif
