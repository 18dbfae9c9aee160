//! `tempo.mid` and `tempo.wav` read back: the MIDI tempo map gives the plan's time, the
//! click falls on every beat with the accent on each bar's first, and the WAV lasts as long
//! as the plan.

use dragon_core::solve::tempo::{STATION_STEP_M, SectionCount, TempoPlan, plan_sections};
use dragon_io::beats::{Drum, SAMPLE_RATE_HZ, TICKS_PER_BEAT, click_wav, tempo_midi};
use dragon_io::config::Config;
use midly::{MetaMessage, MidiMessage, Smf, Timing, TrackEventKind};

const FIGURE: &str = include_str!("../../../routes/u-turn.toml");

fn sectioned(k: usize) -> TempoPlan {
    let config = Config::from_toml(FIGURE, "u-turn").unwrap();
    let p = config.performance().unwrap();
    let limits = config.tempo_limits();
    let (_, s) = plan_sections(&p, &limits, STATION_STEP_M, SectionCount::AtMost(k)).unwrap();
    s.plan
}

const DRUM: Drum = Drum {
    stride_m: 0.7,
    beats_per_bar: 4,
};

#[test]
fn the_midi_tempo_map_gives_the_planned_time() {
    for k in [1, 3] {
        let plan = sectioned(k);
        let bytes = tempo_midi(&plan, DRUM).unwrap();
        let smf = Smf::parse(&bytes).unwrap();
        assert_eq!(smf.header.timing, Timing::Metrical(TICKS_PER_BEAT.into()));
        assert_eq!(smf.tracks.len(), 1);
        let ppq = f64::from(TICKS_PER_BEAT);
        let (mut time_s, mut tempo_us) = (0.0, 500_000.0);
        let (mut tick, mut clicks, mut accents) = (0_u64, 0, 0);
        let mut tempi = Vec::new();
        let mut end = None;
        for ev in &smf.tracks[0] {
            let delta = u32::from(ev.delta);
            time_s += f64::from(delta) / ppq * tempo_us * 1e-6;
            tick += u64::from(delta);
            match ev.kind {
                TrackEventKind::Meta(MetaMessage::Tempo(t)) => {
                    tempo_us = f64::from(u32::from(t));
                    tempi.push(60e6 / tempo_us);
                }
                TrackEventKind::Meta(MetaMessage::TimeSignature(n, d, _, _)) => {
                    assert_eq!((n, d), (4, 2));
                }
                TrackEventKind::Meta(MetaMessage::EndOfTrack) => end = Some(time_s),
                TrackEventKind::Midi { channel, message } => {
                    assert_eq!(u8::from(channel), 9, "the drum channel, 10");
                    if let MidiMessage::NoteOn { key, vel } = message {
                        assert_eq!(tick % u64::from(TICKS_PER_BEAT), 0, "on a beat");
                        let beat = tick / u64::from(TICKS_PER_BEAT);
                        let accent = u8::from(key) == 76;
                        assert_eq!(accent, beat % 4 == 0, "beat {beat}");
                        assert!(u8::from(vel) > 0);
                        clicks += 1;
                        accents += usize::from(accent);
                    }
                }
                _ => {}
            }
        }
        let end = end.expect("an end of track");
        eprintln!(
            "{k} sections: MIDI {end} s against the plan's {} s, {clicks} clicks, {} tempi",
            plan.time_s,
            tempi.len()
        );
        assert!((end - plan.time_s).abs() < 0.1, "{end} s");
        let beats = ((plan.span_m.1 - plan.span_m.0) / DRUM.stride_m).floor() as usize;
        assert!(
            clicks == beats + 1 || clicks == beats,
            "{clicks} clicks, {beats} beats"
        );
        assert_eq!(accents, clicks.div_ceil(4));
        // Past the first and before the last beat, where the head is at rest, the tempo
        // moves by at most a step of 1 BPM (and rounding) at a time.
        let worst = tempi[1..tempi.len() - 1]
            .windows(2)
            .filter(|w| w[0] > 30.0 && w[1] > 30.0)
            .map(|w| (w[1] - w[0]).abs())
            .fold(0.0, f64::max);
        assert!(worst <= 1.0 + 1e-3, "a step of {worst} BPM");
    }
}

#[test]
fn the_click_track_lasts_as_long_as_the_plan() {
    let plan = sectioned(2);
    let bytes = click_wav(&plan, DRUM).unwrap();
    let reader = hound::WavReader::new(std::io::Cursor::new(bytes)).unwrap();
    let spec = reader.spec();
    assert_eq!((spec.channels, spec.sample_rate), (1, SAMPLE_RATE_HZ));
    let seconds = f64::from(reader.duration()) / f64::from(SAMPLE_RATE_HZ);
    assert!(
        (seconds - plan.time_s).abs() <= plan.time_s / f64::from(SAMPLE_RATE_HZ),
        "{seconds} s against {} s",
        plan.time_s
    );
    // A click starts on every beat: the sample there is silent before and sounding after.
    let samples: Vec<i16> = reader.into_samples().map(Result::unwrap).collect();
    let first = dragon_io::beats::beat_times_s(&plan, DRUM.stride_m)[1];
    let at = (first * f64::from(SAMPLE_RATE_HZ)).round() as usize;
    assert!(samples[at - 10..at].iter().all(|&s| s == 0));
    assert!(samples[at..at + 100].iter().any(|&s| s.abs() > 1000));
}
