/* The manual page (man/3dgen.1) against the program: every option that
 * 3dgen --help and each command's --help name must be described there, so
 * that an option added to a command cannot be left out of the page. */
#include "support.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>

#define MAN_PAGE "man/3dgen.1"
#define OUT "build/test-output/man"

static const char *bin(void)
{
    const char *b = getenv("BIN");
    return b ? b : "build/3dgen";
}

/* The standard output of `3dgen ARGS` (malloc'd), NULL if it failed. */
static char *help_text(const char *args)
{
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "%s %s >%s/help.txt 2>/dev/null", bin(), args, OUT);
    int status = system(cmd);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return NULL;
    return tg_read_text(OUT "/help.txt", NULL);
}

/* The page as a reader sees it: roff's \- as -, font changes and \& gone. */
static char *man_plain_text(void)
{
    char *roff = tg_read_text(MAN_PAGE, NULL);
    if (!roff) return NULL;
    char *out = roff;
    for (const char *p = roff; *p;) {
        if (p[0] == '\\' && p[1] == '-') *out++ = '-', p += 2;
        else if (p[0] == '\\' && p[1] == 'f' && p[2]) p += 3;
        else if (p[0] == '\\' && p[1] == '&') p += 2;
        else *out++ = *p++;
    }
    *out = 0;
    return roff;
}

static int option_char(char c) { return isalnum((unsigned char)c) || c == '-' || c == '_'; }

/* Whether `word` occurs in text with no option character either side. */
static int has_word(const char *text, const char *word)
{
    size_t n = strlen(word);
    for (const char *p = strstr(text, word); p; p = strstr(p + 1, word))
        if ((p == text || !option_char(p[-1])) && !option_char(p[n])) return 1;
    return 0;
}

/* The next option named in help text from *pos: --word or -x (one letter),
 * starting a word. Copies it to out and returns 1, or returns 0 at the end. */
static int next_option(const char **pos, char *out, size_t size)
{
    for (const char *p = *pos; *p; p++) {
        if (p[0] != '-' || (p > *pos && option_char(p[-1]))) continue;
        size_t n;
        if (p[1] == '-' && isalnum((unsigned char)p[2])) {
            for (n = 2; option_char(p[n]); n++) {}
        } else if (isalpha((unsigned char)p[1]) && !option_char(p[2])) {
            n = 2;
        } else {
            continue;
        }
        if (n >= size) n = size - 1;
        memcpy(out, p, n);
        out[n] = 0;
        *pos = p + n;
        return 1;
    }
    return 0;
}

/* The commands 3dgen --help lists: its lines "  NAME ..." and "  [NAME] ...". */
static int list_commands(const char *help, char names[][32], int max)
{
    int count = 0;
    for (const char *line = help; line && *line && count < max; line = strchr(line, '\n') ? strchr(line, '\n') + 1 : NULL) {
        if (strncmp(line, "  ", 2) != 0) continue;
        const char *p = line + 2;
        if (*p == '[') p++;
        size_t n = 0;
        while (islower((unsigned char)p[n]) && n < 31) n++;
        if (n == 0) continue;
        memcpy(names[count], p, n);
        names[count][n] = 0;
        count++;
    }
    return count;
}

/* Checks every option of one help text; returns how many it checked. */
static int check_options_in_man(const char *help, const char *who, const char *man)
{
    int checked = 0, missing = 0;
    char option[64];
    for (const char *p = help; next_option(&p, option, sizeof option);) {
        checked++;
        if (!has_word(man, option)) {
            print_error(MAN_PAGE ": expected option %s (named by %s), found none\n", option, who);
            missing++;
        }
    }
    assert_int_equal(missing, 0);
    return checked;
}

static void test_every_option_in_help_is_in_the_man_page(void **state)
{
    (void)state;
    mkdir("build", 0777), mkdir("build/test-output", 0777), mkdir(OUT, 0777);
    char *man = man_plain_text();
    assert_non_null(man);
    char *top = help_text("--help");
    assert_non_null(top);
    check_options_in_man(top, "3dgen --help", man);

    char names[16][32];
    int count = list_commands(top, names, 16);
    /* view render fly export info explain at least: the listing was read. */
    assert_true(count >= 6);
    int checked = 0;
    for (int i = 0; i < count; i++) {
        if (!has_word(man, names[i])) print_error(MAN_PAGE ": expected command %s, found none\n", names[i]);
        assert_true(has_word(man, names[i]));
        char args[600], who[640];  /* room for what the compiler cannot bound */
        snprintf(args, sizeof args, "%s --help", names[i]);
        snprintf(who, sizeof who, "3dgen %s", args);
        char *help = help_text(args);
        assert_non_null(help);
        checked += check_options_in_man(help, who, man);
        free(help);
    }
    /* render's help alone names some twenty options: they were found. */
    assert_true(checked >= 40);
    free(top);
    free(man);
}

/* The extraction itself: options start a word, ffmpeg's and hyphenated
 * words are told apart, and a missing option is noticed. */
static void test_options_are_read_from_help_text(void **state)
{
    (void)state;
    const char *help = "  --size WxH  [--up X,Y,Z]  top-left -o OUT (--fill-rule none) 4.5 -89 -frame";
    const char *want[] = {"--size", "--up", "-o", "--fill-rule"};
    const char *p = help;
    char option[64];
    int n = 0;
    while (next_option(&p, option, sizeof option)) {
        assert_true(n < 4);
        assert_string_equal(option, want[n]);
        n++;
    }
    assert_int_equal(n, 4);
    assert_true(has_word("see --sides N.", "--sides"));
    assert_false(has_word("see --sides-max N", "--sides"));
    assert_false(has_word("see ---sides", "--sides"));
}

/* The section of the page's COMMANDS that starts with the line `start`,
 * up to the next .TP (malloc'd), or NULL. */
static char *command_entry(const char *man, const char *start)
{
    const char *section = strstr(man, ".SH COMMANDS\n");
    const char *a = section ? strstr(section, start) : NULL;
    if (!a) return NULL;
    const char *b = strstr(a + strlen(start), ".TP\n");
    size_t n = b ? (size_t)(b - a) : strlen(a);
    char *out = malloc(n + 1);
    if (out) memcpy(out, a, n), out[n] = 0;
    return out;
}

/* view, export and info list their options one by one in COMMANDS: the
 * list must be exactly what the command's --help names (less -o and -h,
 * which the synopsis and every command have), so that neither is stale. */
static void test_command_entries_list_exactly_their_options(void **state)
{
    (void)state;
    mkdir("build", 0777), mkdir("build/test-output", 0777), mkdir(OUT, 0777);
    static const struct { const char *command, *entry; } commands[] = {
        {"view", ".RB [ view ]"}, {"export", ".B export "}, {"info", ".B info "}};
    char *man = man_plain_text();
    assert_non_null(man);
    for (size_t c = 0; c < sizeof commands / sizeof commands[0]; c++) {
        char args[64], option[64];
        snprintf(args, sizeof args, "%s --help", commands[c].command);
        char *help = help_text(args), *entry = command_entry(man, commands[c].entry);
        assert_non_null(help);
        assert_non_null(entry);
        int differ = 0, listed = 0;
        for (const char *p = help; next_option(&p, option, sizeof option);) {
            if (!strcmp(option, "-o") || !strcmp(option, "--output") || !strcmp(option, "-h") || !strcmp(option, "--help")) continue;
            if (!has_word(entry, option)) print_error(MAN_PAGE ": %s: expected %s in its list, found none\n", commands[c].command, option), differ++;
        }
        for (const char *p = entry; next_option(&p, option, sizeof option);) {
            if (strncmp(option, "--", 2) != 0) continue;
            listed++;
            if (!has_word(help, option)) print_error(MAN_PAGE ": %s: lists %s, which 3dgen %s does not take\n", commands[c].command, option, args), differ++;
        }
        assert_int_equal(differ, 0);
        assert_true(listed >= 5);
        free(help);
        free(entry);
    }
    free(man);
}

/* The page's header carries the version the program prints. */
static void test_man_page_names_this_version(void **state)
{
    (void)state;
    char *man = man_plain_text();
    assert_non_null(man);
    assert_non_null(strstr(man, ".TH 3DGEN 1 "));
    assert_non_null(strstr(man, "\"3dgen " TG_VERSION_STRING "\""));
    free(man);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_options_are_read_from_help_text),
        cmocka_unit_test(test_every_option_in_help_is_in_the_man_page),
        cmocka_unit_test(test_command_entries_list_exactly_their_options),
        cmocka_unit_test(test_man_page_names_this_version),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
