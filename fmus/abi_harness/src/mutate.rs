//! Seeded mutation of valid inputs: property tests that a reader of untrusted bytes (a
//! modelDescription, an SSD, a serialized FMU state) never panics, hangs or accepts garbage.
//!
//! A fixed seed makes every run check the same cases, so a failure reproduces; the case
//! count is [`cases`] (raise `BRIDGE_FUZZ_CASES` for a longer local search). Each case
//! applies one to four edits: a flipped bit, a random byte, a deleted or duplicated span, a
//! truncation, or a token that readers of XML and numbers find hard (entities, huge or
//! non-finite numbers, CDATA, NUL).

use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};

/// Tokens that stress XML and number parsers.
const TOKENS: &[&[u8]] = &[
    b"<",
    b">",
    b"\"",
    b"&amp;",
    b"&#0;",
    b"&e;",
    b"<!DOCTYPE a [<!ENTITY e \"xxxxxxxx\">]>",
    b"<![CDATA[",
    b"]]>",
    b"\0",
    b"-1",
    b"0",
    b"4294967296",
    b"18446744073709551616",
    b"1e400",
    b"NaN",
    b"-inf",
    b"../../",
    b"/etc/passwd",
    b"\xff\xfe",
];

/// The number of cases per property: `BRIDGE_FUZZ_CASES` if set, else `default`.
pub fn cases(default: usize) -> usize {
    std::env::var("BRIDGE_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// Run `check` on mutated `input`; a panic fails the property, naming `what`, the case and
/// the input's bytes (so that the case reproduces by hand).
pub fn no_panic(what: &str, case: usize, input: &[u8], check: impl FnOnce()) {
    let run = std::panic::AssertUnwindSafe(check);
    if std::panic::catch_unwind(run).is_err() {
        panic!(
            "{what}: case {case} panicked on {:?}",
            String::from_utf8_lossy(input)
        );
    }
}

/// The property loop: `cases(default_cases)` mutations of `originals` in turn (seeded by
/// `seed`), each given to `accepts` under [`no_panic`]; returns how many it accepted (so
/// that a test can require the mutations not to be all fatal).
pub fn accepted_mutations(
    what: &str,
    seed: u64,
    default_cases: usize,
    originals: &[&str],
    mut accepts: impl FnMut(usize, &[u8]) -> bool,
) -> usize {
    let mut mutator = Mutator::new(seed);
    let mut accepted = 0;
    for case in 0..cases(default_cases) {
        let input = mutator.mutate(originals[case % originals.len()].as_bytes());
        no_panic(what, case, &input, || {
            if accepts(case, &input) {
                accepted += 1;
            }
        });
    }
    accepted
}

/// A seeded source of mutated inputs.
pub struct Mutator {
    rng: ChaCha8Rng,
}

impl Mutator {
    /// A mutator whose cases are fixed by `seed`.
    pub fn new(seed: u64) -> Self {
        Self {
            rng: ChaCha8Rng::seed_from_u64(seed),
        }
    }

    fn below(&mut self, n: usize) -> usize {
        (self.rng.next_u64() % n.max(1) as u64) as usize
    }

    /// `input` with one to four random edits.
    pub fn mutate(&mut self, input: &[u8]) -> Vec<u8> {
        let mut out = input.to_vec();
        for _ in 0..1 + self.below(4) {
            let at = self.below(out.len() + 1);
            match self.below(6) {
                0 if at < out.len() => out[at] ^= 1 << self.below(8),
                1 if at < out.len() => out[at] = self.rng.next_u64() as u8,
                2 => {
                    let end = (at + 1 + self.below(64)).min(out.len());
                    out.drain(at.min(end)..end);
                }
                3 => {
                    let end = (at + 1 + self.below(256)).min(out.len());
                    let span = out[at.min(end)..end].to_vec();
                    out.splice(at..at, span);
                }
                4 => out.truncate(at),
                _ => {
                    let token = TOKENS[self.below(TOKENS.len())];
                    out.splice(at..at, token.iter().copied());
                }
            }
        }
        out
    }
}
