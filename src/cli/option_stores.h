/* Where each option's value goes once read (option_stores.c): the store
 * functions the table of options (option_table.c) names. Each returns
 * CLI_STORED, CLI_REFUSED (the table's message follows) or CLI_REPORTED. */
#ifndef TG_CLI_OPTION_STORES_H
#define TG_CLI_OPTION_STORES_H

#include "option_table.h"

int cli_store_at(cli_options *o, const cli_value *v);
int cli_store_preset(cli_options *o, const cli_value *v);
int cli_store_fill_rule(cli_options *o, const cli_value *v);
int cli_store_pipeline(cli_options *o, const cli_value *v);
int cli_store_view(cli_options *o, const cli_value *v);
int cli_store_stage(cli_options *o, const cli_value *v);
int cli_store_size(cli_options *o, const cli_value *v);
int cli_store_turn(cli_options *o, const cli_value *v);
int cli_store_rotate(cli_options *o, const cli_value *v);
int cli_store_eye(cli_options *o, const cli_value *v);
int cli_store_aim(cli_options *o, const cli_value *v);
int cli_store_up(cli_options *o, const cli_value *v);
int cli_store_background(cli_options *o, const cli_value *v);
int cli_store_frames(cli_options *o, const cli_value *v);
int cli_store_path(cli_options *o, const cli_value *v);
int cli_store_route(cli_options *o, const cli_value *v);
int cli_store_pixel(cli_options *o, const cli_value *v);
int cli_store_max_memory(cli_options *o, const cli_value *v);
int cli_store_path_column(cli_options *o, const cli_value *v);
int cli_store_contours(cli_options *o, const cli_value *v);
int cli_store_radius_array(cli_options *o, const cli_value *v);
int cli_store_color_by(cli_options *o, const cli_value *v);
int cli_store_range(cli_options *o, const cli_value *v);

#endif
