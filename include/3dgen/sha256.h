/* 3dgen/sha256.h - SHA-256 (FIPS 180-4), for exact hashes of decoded pixels.
 * Links against: the C standard library only. */
#ifndef TG_SHA256_H
#define TG_SHA256_H

#include <stddef.h>
#include <stdint.h>

typedef struct tg_sha256 {
    uint32_t state[8];
    uint64_t length;
    uint8_t block[64];
    size_t used;
} tg_sha256;

void tg_sha256_init(tg_sha256 *s);
void tg_sha256_update(tg_sha256 *s, const void *data, size_t size);
void tg_sha256_final(tg_sha256 *s, uint8_t digest[32]);
/* Hex digest of a buffer into out[65]. */
void tg_sha256_hex(const void *data, size_t size, char out[65]);

#endif
