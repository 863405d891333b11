/* SPDX-License-Identifier: MIT
 * app/cli.h - the command line's pieces beside main(): error reports with their exit status,
 * and the `check` command. */
#ifndef FSI_CLI_H
#define FSI_CLI_H
#include "app/case.h"

#define FSI_EXIT_INPUT 2 /* bad input (deck, flags); 1 is a run-time failure */

/** Print the error @p e (a deck error: its located first line) and return the exit status. */
int fsi_cli_report(fsi_err e);
/** `sphfsi check`: the case's bodies, particles, stable step and what sets it, the coupling's
 *  substeps, memory (the resident set's growth from @p rss0, taken before the deck was read;
 *  per rank at -np @p np when > 1) and run-time estimates (real steps timed); writes nothing.
 *  Returns the exit status. */
int fsi_cli_check(struct fsi_case *c, int np, size_t rss0);
/** The process's resident set now [bytes] (0 where /proc is not mounted). */
size_t fsi_cli_resident(void);
/** Its peak resident set so far [bytes]. */
size_t fsi_cli_resident_peak(void);

#endif /* FSI_CLI_H */
