/* The 3dgen command's options, each described once (option_table.c): its
 * name, its value, its help, the commands that take it and where it is
 * stored. cli_parse reads the command line with it, and cli_print_help
 * (help.c) writes each command's --help from it. */
#ifndef TG_CLI_OPTION_TABLE_H
#define TG_CLI_OPTION_TABLE_H

#include <stddef.h>
#include <stdio.h>

#include "cli.h"

/* A limit of a header's (a plain number) as messages and help say it. */
#define CLI_STR(x) CLI_STR_(x)
#define CLI_STR_(x) #x

/* The commands, one bit each: the set that takes an option. */
enum {
    CLI_VIEW = 1 << 0,
    CLI_RENDER = 1 << 1,
    CLI_FLY = 1 << 2,
    CLI_EXPORT = 1 << 3,
    CLI_INFO = 1 << 4,
    CLI_EXPLAIN = 1 << 5,
    CLI_EVERY = (1 << 6) - 1
};

/* How an option's value is read before it is stored. An option with no
 * store function is stored at its offset in cli_options, in the field's
 * type that the reading names. */
typedef enum {
    CLI_FLAG,     /* no value; an int set to 1 */
    CLI_TEXT,     /* the text as given; a const char * */
    CLI_WORD,     /* one of the metavar's words ("front|back") or `also`; an int, its place */
    CLI_SWITCH,   /* on or off; an int, 1 or 0 */
    CLI_DECIMAL,  /* a decimal number from lo to hi; a double */
    CLI_WHOLE     /* a whole number from lo to hi; an int */
} cli_reading;

/* A value as read: the option's name as given, its text, and what the
 * reading made of it (the number, or the word's place in the list). */
typedef struct cli_value {
    const char *name, *text;
    double number;
    int word;
} cli_value;

/* What a store returns: stored; refused, the table's message to follow;
 * refused with a message of its own, already printed. */
enum { CLI_STORED = 0, CLI_REFUSED = 1, CLI_REPORTED = 2 };

/* A command whose help says an option otherwise: its metavar (NULL: the
 * option's) and its line. */
typedef struct cli_help_variant {
    unsigned commands;
    const char *metavar, *help;
} cli_help_variant;

typedef struct cli_option {
    const char *name;
    const char *alias;        /* "-o" for --output; NULL */
    unsigned commands;        /* CLI_RENDER | CLI_FLY ... */
    cli_reading reading;
    const char *metavar;      /* as help shows the value; NULL for a flag */
    const char *also;         /* CLI_WORD: one more word taken, not shown (the default) */
    double lo, hi;            /* CLI_DECIMAL, CLI_WHOLE */
    const char *expected;     /* a refused value's message: "expected ..." (a CLI_WORD's
                               * comes from its metavar; NULL: the store says its own) */
    const char *help;         /* one line or more, split by '\n' */
    cli_help_variant variant[2];
    int (*store)(cli_options *o, const cli_value *v);  /* NULL: stored at offset */
    size_t offset;            /* offsetof(cli_options, ...), never 0 (the command's name) */
} cli_option;

/* A subcommand: its bit, how its help starts and ends. */
typedef struct cli_command {
    const char *name;
    unsigned bit;
    int file_optional;        /* view: no FILE is the built-in model */
    const char *usage;        /* the first line of its help */
    const char *notes;        /* after the options */
} cli_command;

/* The table, in the order help lists it. */
const cli_option *cli_options_table(size_t *count);
/* The option called `name` (its name or its alias), or NULL. */
const cli_option *cli_find_option(const char *name);
/* The command called `name`, or NULL. */
const cli_command *cli_find_command(const char *name);
/* The commands in the order 3dgen --help lists them. */
const cli_command *cli_commands_table(size_t *count);

/* The metavar and help line the option has in `command`'s help. */
cli_help_variant cli_option_help(const cli_option *opt, const cli_command *command);
/* `command`'s --help text. */
void cli_print_help(const cli_command *command, FILE *f);

/* The readers of numbers, lists and words (values.c). Every number an
 * option takes is read as centreline files read theirs: decimal only. */
int cli_read_decimal(const char *s, double lo, double hi, double *out);
int cli_read_whole(const char *s, long lo, long hi, long *out);
int cli_read_list(const char *s, int count, double lo, double hi, double *out);
int cli_read_size(const char *s, int *w, int *h);
/* s's place among the words of "a|b|c" (then `also`, which may be NULL), or -1. */
int cli_read_word(const char *s, const char *words, const char *also);
/* "a|b|c" as a message says it: "a, b or c" (cut to fit size). */
const char *cli_words_text(const char *words, char *buf, size_t size);

#endif
