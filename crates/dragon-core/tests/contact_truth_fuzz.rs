//! The contact search's fuzz target (fuzz/, run by `cargo fuzz` on a nightly compiler) as a
//! property test on stable: the same body, fed 200 pseudo-random byte strings from a fixed
//! seed, so that every run checks the same cases in bounded time.

#[path = "../../../fuzz/body/contact_truth.rs"]
mod body;

/// xorshift64*, as the generator of contact_truth.rs.
struct Draw(u64);

impl Draw {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
}

/// Strings `from..to` of the fixed sequence of 200, each through the body.
fn random_bytes(from: usize, to: usize) {
    let mut draw = Draw(0xf022_c0de_0b5e_55ed);
    let mut built = 0;
    for index in 0..to {
        // Long enough, mostly, for every byte the body reads to be random.
        let len = 24 + (draw.next() % 72) as usize;
        let data: Vec<u8> = (0..len).map(|_| (draw.next() >> 56) as u8).collect();
        if index >= from && body::compared(&data) {
            built += 1;
        }
    }
    assert!(
        built * 2 >= to - from,
        "only {built} of {} inputs could be built",
        to - from
    );
}

// 200 strings in two tests, which the test harness runs side by side.
#[test]
fn random_bytes_against_the_reference_0() {
    random_bytes(0, 100);
}

#[test]
fn random_bytes_against_the_reference_1() {
    random_bytes(100, 200);
}

#[test]
fn short_inputs_are_descriptions_too() {
    for data in [&[][..], &[0], &[1], &[3, 0, 0], &[255; 8]] {
        body::check(data);
    }
}
