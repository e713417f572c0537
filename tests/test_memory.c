/* Out of memory goes to the caller's hook (include/neatm/memory.h): the library never prints
 * nor decides for the caller how to end. */
#include "helpers.h"
#include "util.h"

#include <setjmp.h>
#include <signal.h>
#include <stdint.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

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

static void return_anyway(void *ctx, size_t size)
{
    (void)ctx;
    (void)size;
}

/* Without a hook, or with one that returns, the library cannot go on: it ends the process by
 * a trap (SIGILL), neither printing nor calling abort() or exit() (neatm/memory.h). In a child,
 * so that the test itself goes on. */
static int end_of_a_child_out_of_memory(neatm_out_of_memory_fn hook)
{
    pid_t pid = fork();
    ck_assert_int_ge(pid, 0);
    if (pid == 0) {
        struct rlimit no_core = {0, 0};
        setrlimit(RLIMIT_CORE, &no_core); /* the trap's core dump: none wanted */
        neatm_set_out_of_memory(hook, NULL);
        void *p = neatm_xmalloc(SIZE_MAX / 4);
        _exit(p ? 3 : 4); /* not reached */
    }
    int wstatus = 0;
    ck_assert_int_eq(waitpid(pid, &wstatus, 0), pid);
    return WIFSIGNALED(wstatus) ? WTERMSIG(wstatus) : -WEXITSTATUS(wstatus);
}

START_TEST(without_a_hook_the_process_ends_in_a_trap)
{
    ck_assert_int_eq(end_of_a_child_out_of_memory(NULL), SIGILL);
    ck_assert_int_eq(end_of_a_child_out_of_memory(return_anyway), SIGILL);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("memory");
    TCase *tc = tcase_create("memory");
    tcase_add_test(tc, the_hook_is_called_with_the_size_asked_for);
    tcase_add_test(tc, memory_that_exists_never_calls_the_hook);
    tcase_add_test(tc, without_a_hook_the_process_ends_in_a_trap);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
