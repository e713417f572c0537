/* Out of memory goes to the caller's hook (include/neatm/memory.h): the library never prints
 * nor decides for the caller how to end. */
#include "helpers.h"
#include "util.h"

#include <setjmp.h>
#include <stdint.h>
#include <stdlib.h>

static jmp_buf back;
static size_t asked;
static int calls;
static int token;

static void note_and_jump(void *ctx, size_t size)
{
    ck_assert_ptr_eq(ctx, &token);
    asked = size;
    calls++;
    longjmp(back, 1);
}

START_TEST(the_hook_is_called_with_the_size_asked_for)
{
    /* More than any machine has: malloc refuses it (ASan told to return NULL, meson.build). */
    const size_t huge = SIZE_MAX / 4;
    neatm_set_out_of_memory(note_and_jump, &token);
    calls = 0;
    if (setjmp(back) == 0) {
        void *p = neatm_xmalloc(huge);
        ck_abort_msg("neatm_xmalloc returned %p for %zu bytes", p, huge);
    }
    ck_assert_int_eq(calls, 1);
    ck_assert_uint_eq(asked, huge);
    if (setjmp(back) == 0) {
        void *p = neatm_xcalloc(huge, 2);
        ck_abort_msg("neatm_xcalloc returned %p", p);
    }
    ck_assert_int_eq(calls, 2);
    if (setjmp(back) == 0) {
        void *p = neatm_xrealloc(NULL, huge);
        ck_abort_msg("neatm_xrealloc returned %p", p);
    }
    ck_assert_int_eq(calls, 3);
    ck_assert_uint_eq(asked, huge);
    neatm_set_out_of_memory(NULL, NULL);
}
END_TEST

START_TEST(memory_that_exists_never_calls_the_hook)
{
    neatm_set_out_of_memory(note_and_jump, &token);
    calls = 0;
    void *p = neatm_xmalloc(1 << 20);
    free(p);
    ck_assert_int_eq(calls, 0);
    neatm_set_out_of_memory(NULL, NULL);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("memory");
    TCase *tc = tcase_create("memory");
    tcase_add_test(tc, the_hook_is_called_with_the_size_asked_for);
    tcase_add_test(tc, memory_that_exists_never_calls_the_hook);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
