/* The one signal flag of the command line (experiments/lib/interrupt.h). */
#define _POSIX_C_SOURCE 200809L

#include "interrupt.h"

#include <signal.h>
#include <stdatomic.h>
#include <string.h>

/* Lock-free, so both signal-safe and visible to every thread. */
static atomic_int received;

static void on_signal(int sig)
{
    atomic_store(&received, sig);
}

void interrupt_install(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

int interrupt_signal(void)
{
    return atomic_load(&received);
}
