/* The registry of temporary files being written, so that Ctrl-C (SIGINT),
 * SIGTERM or SIGHUP does not leave a half-written OUT.0.tmp beside an
 * output: the handler removes every one still there, then raises the signal
 * again with its default action, so the process dies of it as it would have.
 *
 * This is the program's one piece of mutable global state (the library has
 * none): a signal handler has no way to be handed a pointer, so the registry
 * is a static here, and the writers of src/io reach it only through the
 * tg_temp_hook that cli_temporaries() returns and the commands pass in.
 *
 * Everything the handler touches is a lock-free atomic or a name that no
 * thread changes while the handler may read it, and it calls only unlink,
 * sigaction and raise (async-signal-safe). A slot goes
 *   FREE -> FILLING (a writer claims it and copies the name in)
 *        -> CREATING (the file is being made) -> LIVE (it exists)
 *        -> FREE (renamed into place or removed),
 * and the handler takes LIVE slots (-> TAKEN) to remove their files. A
 * writer holds the signals blocked from FILLING to LIVE, so the handler
 * never runs on a thread in the middle of making a file, and it waits for
 * the other threads' makings to finish (a few system calls) before looking:
 * a file made while the handler runs is not missed. A writer that finds the
 * program stopping does not make its file. */
#define _POSIX_C_SOURCE 200809L /* sigaction, pthread_sigmask */
#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <string.h>

#ifdef _WIN32
#define remove_file remove
#else
#include <pthread.h>
#include <unistd.h>
#define remove_file unlink
#endif

#include "3dgen/image.h"
#include "cli.h"

#if ATOMIC_INT_LOCK_FREE != 2
#error "the signal handler needs lock-free atomic ints"
#endif

/* More than the temporary files 3dgen has open at once: one per fly worker
 * (at most 64) or one for render and export. */
#define SLOTS 128

enum { FREE, FILLING, CREATING, LIVE, TAKEN };

typedef struct slot {
    atomic_int state;
    char name[TG_ATOMIC_TMP_SIZE];
} slot;

typedef struct registry {
    slot slots[SLOTS];
    atomic_int stopping;  /* set by the handler: make no more files */
} registry;

static registry temporaries;  /* the one exception (see above) */

static const int SIGNALS[] = {
    SIGINT, SIGTERM,
#ifdef SIGHUP
    SIGHUP,
#endif
};
#define SIGNAL_COUNT (sizeof SIGNALS / sizeof SIGNALS[0])

/* Blocks (or unblocks) the handled signals on this thread. */
static void hold_signals(int hold)
{
#ifdef _WIN32
    (void)hold; /* Windows runs the handler on a thread of its own */
#else
    sigset_t set;
    sigemptyset(&set);
    for (size_t i = 0; i < SIGNAL_COUNT; i++) sigaddset(&set, SIGNALS[i]);
    pthread_sigmask(hold ? SIG_BLOCK : SIG_UNBLOCK, &set, NULL);
#endif
}

/* The ticket is the slot; UNTRACKED if every slot is taken (which 3dgen's
 * writers never reach: the file is then written without the registry). */
#define UNTRACKED SLOTS

static int creating(void *self, const char *tmp)
{
    registry *r = self;
    hold_signals(1);
    for (int i = 0; i < SLOTS && strlen(tmp) < sizeof r->slots[i].name; i++) {
        int expected = FREE;
        if (!atomic_compare_exchange_strong(&r->slots[i].state, &expected, FILLING)) continue;
        strcpy(r->slots[i].name, tmp);
        atomic_store(&r->slots[i].state, CREATING);
        /* After CREATING is visible: either the handler sees this slot, or
         * this load sees that it has run. */
        if (atomic_load(&r->stopping)) {
            atomic_store(&r->slots[i].state, FREE);
            hold_signals(0);
            return -1;  /* the program is ending: make no file */
        }
        return i;  /* the signals stay held until created() */
    }
    return UNTRACKED;
}

static void created(void *self, int ticket, int made)
{
    registry *r = self;
    if (ticket != UNTRACKED) atomic_store(&r->slots[ticket].state, made ? LIVE : FREE);
    hold_signals(0);
}

static void gone(void *self, int ticket)
{
    registry *r = self;
    int expected = LIVE;  /* TAKEN: the handler has it, and the program is ending */
    if (ticket != UNTRACKED) atomic_compare_exchange_strong(&r->slots[ticket].state, &expected, FREE);
}

static void remove_temporaries(int sig)
{
    registry *r = &temporaries;
    atomic_store(&r->stopping, 1);
    for (int i = 0; i < SLOTS; i++) {
        slot *s = &r->slots[i];
        int state;
        while ((state = atomic_load(&s->state)) == FILLING || state == CREATING) continue;
        int expected = LIVE;
        if (atomic_compare_exchange_strong(&s->state, &expected, TAKEN)) remove_file(s->name);
    }
#ifdef _WIN32
    signal(sig, SIG_DFL);
#else
    struct sigaction fallback;
    memset(&fallback, 0, sizeof fallback);
    fallback.sa_handler = SIG_DFL;
    sigemptyset(&fallback.sa_mask);
    sigaction(sig, &fallback, NULL);
#endif
    raise(sig);  /* delivered as the handler returns: the default action ends the process */
}

/* Installs the handler for sig unless sig is ignored (as nohup and
 * background jobs of a shell ask: they stay ignored). */
static void handle(int sig)
{
#ifdef _WIN32
    if (signal(sig, remove_temporaries) == SIG_IGN) signal(sig, SIG_IGN);
#else
    struct sigaction now, mine;
    if (sigaction(sig, NULL, &now) != 0 || now.sa_handler == SIG_IGN) return;
    memset(&mine, 0, sizeof mine);
    mine.sa_handler = remove_temporaries;
    sigemptyset(&mine.sa_mask);
    for (size_t i = 0; i < SIGNAL_COUNT; i++) sigaddset(&mine.sa_mask, SIGNALS[i]);  /* one handler at a time */
    sigaction(sig, &mine, NULL);
#endif
}

const tg_temp_hook *cli_temporaries(void)
{
    static const tg_temp_hook hook = {creating, created, gone, &temporaries};
    static atomic_int installed;
    if (!atomic_exchange(&installed, 1))
        for (size_t i = 0; i < SIGNAL_COUNT; i++) handle(SIGNALS[i]);
    return &hook;
}
