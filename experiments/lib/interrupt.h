/* SIGINT and SIGTERM end long work cleanly: the handler only records the
 * signal, and the runs poll it (a sample callback returns non-zero, a
 * search stops taking candidates), remove their temporary files and exit
 * with 128 + the signal. */
#ifndef HORSE_INTERRUPT_H
#define HORSE_INTERRUPT_H

void interrupt_install(void);

/* 0, or the signal received since interrupt_install(). Safe from any thread. */
int interrupt_signal(void);

#endif
