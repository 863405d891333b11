/* SPDX-License-Identifier: MIT
 * app/cli.h - the command line's pieces beside main(): error reports with their exit status,
 * and the `check` command. */
#ifndef FSI_CLI_H
#define FSI_CLI_H
#include "app/case.h"

#define FSI_EXIT_INPUT 2 /* bad input (deck, flags); 1 is a run-time failure */

/** Print the error @p e (a deck error: its located first line) and return the exit status. */
int fsi_cli_report(fsi_err e);
/** `sphfsi check`: the case's bodies, particles, stable step, memory and run-time estimates
 *  (a few real steps timed); writes nothing. Returns the exit status. */
int fsi_cli_check(struct fsi_case *c);

#endif /* FSI_CLI_H */
