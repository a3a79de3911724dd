/* Each command's --help, written from the option table (option_table.c):
 * the usage line, one line or more per option the command takes, in the
 * table's order, then what the command has to add. */
#include <string.h>

#include "option_table.h"

/* Where an option's help starts: two spaces, then its name and value in 22
 * columns; a longer one is followed by three spaces. */
#define HELP_COLUMN 24

cli_help_variant cli_option_help(const cli_option *opt, const cli_command *command)
{
    for (size_t i = 0; i < sizeof opt->variant / sizeof opt->variant[0]; i++)
        if (opt->variant[i].commands & command->bit) {
            cli_help_variant v = opt->variant[i];
            if (!v.metavar) v.metavar = opt->metavar;
            return v;
        }
    return (cli_help_variant){command->bit, opt->metavar, opt->help};
}

/* "  -o, --output OUT.png  the image to write", its further lines under
 * the first. */
static void print_option(const cli_option *opt, const cli_command *command, FILE *f)
{
    cli_help_variant h = cli_option_help(opt, command);
    char head[128];
    int n = snprintf(head, sizeof head, "%s%s%s%s%s", opt->alias ? opt->alias : "", opt->alias ? ", " : "", opt->name,
                     h.metavar ? " " : "", h.metavar ? h.metavar : "");
    int pad = n < HELP_COLUMN - 2 ? HELP_COLUMN - 2 - n : 3;
    fprintf(f, "  %s%*s", head, pad, "");
    for (const char *line = h.help;; line += strcspn(line, "\n") + 1) {
        int len = (int)strcspn(line, "\n");
        fprintf(f, "%.*s\n", len, line);
        if (!line[len]) break;
        fprintf(f, "%*s", HELP_COLUMN, "");
    }
}

void cli_print_help(const cli_command *command, FILE *f)
{
    size_t count;
    const cli_option *options = cli_options_table(&count);
    fprintf(f, "%s\n", command->usage);
    for (size_t i = 0; i < count; i++)
        if (options[i].commands & command->bit) print_option(&options[i], command, f);
    fputs(command->notes, f);
    fputs("FILE - reads standard input; -- ends the options. Numbers are decimal, as in model files.\n", f);
}

void cli_help(const cli_options *o)
{
    const cli_command *command = cli_find_command(o->command);
    if (command) cli_print_help(command, stdout);
}
