//! The plan as a drum plays it: `tempo.mid`, a standard MIDI file whose tempo map follows the
//! plan with a click on every beat, and `tempo.wav`, the same click as audio.
//!
//! The head carrier steps once a beat, `stride_m` a step, so beat n falls when the head has
//! come n strides from the span's start, and the tempo is 60·v / stride beats per minute. The
//! tempo map is piecewise constant in beats: it changes where the plan's tempo has moved by a
//! quarter of [`BPM_STEP`] since the last change (so a ramp becomes steps well under 1 BPM
//! even where ticks round them, and a steady section one tempo), and each piece takes the
//! mean tempo that makes it last exactly as long as the plan takes over it. A piece slower
//! than the file can say (the first tick from rest) is merged with its neighbour. The MIDI clock therefore meets the plan's at every change, up to
//! the rounding of a change to a tick and of a tempo to a microsecond.

use dragon_core::solve::tempo::{TempoPlan, beats_per_minute};
use midly::num::{u4, u7, u15, u24, u28};
use midly::{Format, Header, MetaMessage, MidiMessage, Smf, Timing, TrackEvent, TrackEventKind};

/// MIDI ticks per beat (per quarter note).
pub const TICKS_PER_BEAT: u16 = 960;

/// The largest tempo change of one step of the tempo map, BPM.
pub const BPM_STEP: f64 = 1.0;

/// The click track's sample rate, Hz.
pub const SAMPLE_RATE_HZ: u32 = 44_100;

/// The General MIDI percussion channel, 10 (9 counted from 0).
const DRUM_CHANNEL: u8 = 9;

/// The click's drum sounds (General MIDI): a high wood block on the bar's first beat, a low
/// one on the others.
const ACCENT_KEY: u8 = 76;
const BEAT_KEY: u8 = 77;

/// How the drum plays: the carrier's step and the beats in a bar.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drum {
    /// The head carrier's step, m.
    pub stride_m: f64,
    /// The beats in one bar.
    pub beats_per_bar: u32,
}

impl Drum {
    /// A head speed as beats per minute.
    pub fn bpm(&self, head_speed_m_s: f64) -> f64 {
        beats_per_minute(head_speed_m_s, self.stride_m)
    }
}

/// One step of the tempo map: from `tick` on, `micros_per_beat`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TempoStep {
    /// Where it starts, ticks from the performance's start.
    pub tick: u32,
    /// Its tempo, µs a beat.
    pub micros_per_beat: u32,
}

/// The span in ticks: the head's travel in beats, at [`TICKS_PER_BEAT`].
fn tick_of(plan: &TempoPlan, stride_m: f64, station_m: f64) -> u32 {
    let beats = (station_m - plan.span_m.0) / stride_m;
    (beats * f64::from(TICKS_PER_BEAT)).round() as u32
}

/// The plan's time at `tick`, s.
fn time_at_tick(plan: &TempoPlan, stride_m: f64, tick: u32) -> f64 {
    let station = plan.span_m.0 + stride_m * f64::from(tick) / f64::from(TICKS_PER_BEAT);
    if station >= plan.span_m.1 {
        plan.time_s
    } else {
        plan.at_station(station).0
    }
}

/// The tempo map of `plan` for a carrier stepping `stride_m` a beat, and the last tick (the
/// end of the span).
pub fn tempo_map(plan: &TempoPlan, stride_m: f64) -> (Vec<TempoStep>, u32) {
    let end = tick_of(plan, stride_m, plan.span_m.1).max(1);
    // Where the tempo has moved by a step since the last change.
    let mut ticks = vec![0_u32];
    let mut last_bpm = beats_per_minute(plan.stations[0].head_speed_m_s, stride_m);
    for pair in plan.stations.windows(2) {
        let (a, b) = (&pair[0], &pair[1]);
        // Between two stations far apart in tempo, look at the plan in between as well.
        let (bpm_a, bpm_b) = (
            beats_per_minute(a.head_speed_m_s, stride_m),
            beats_per_minute(b.head_speed_m_s, stride_m),
        );
        let pieces = ((bpm_b - bpm_a).abs() / (0.125 * BPM_STEP)).ceil().max(1.0) as usize;
        for j in 1..=pieces {
            let (station, bpm) = if j == pieces {
                (b.station_m, bpm_b)
            } else {
                let at = a.station_m + (b.station_m - a.station_m) * j as f64 / pieces as f64;
                (at, beats_per_minute(plan.at_station(at).1, stride_m))
            };
            // A quarter step from the last change, so that the mean tempi of two pieces
            // differ by well under a step even where ticks round them.
            if (bpm - last_bpm).abs() >= 0.25 * BPM_STEP {
                let tick = tick_of(plan, stride_m, station);
                if tick > *ticks.last().expect("a tick") && tick < end {
                    ticks.push(tick);
                    last_bpm = bpm;
                }
            }
        }
    }
    ticks.push(end);
    let times: Vec<f64> = ticks
        .iter()
        .map(|&t| time_at_tick(plan, stride_m, t))
        .collect();
    // The file's tempo is 24 bits, at most 16.8 s a beat (3.6 BPM): a piece slower than that,
    // as the first tick from rest can be, is merged with the next one (the last with the one
    // before), so that every piece keeps its exact duration.
    let slowest = f64::from((1_u32 << 24) - 1) * 1e-6;
    let too_slow = |a: usize, b: usize| {
        let beats = f64::from(ticks[b] - ticks[a]) / f64::from(TICKS_PER_BEAT);
        times[b] - times[a] > slowest * beats
    };
    let mut kept = vec![0_usize];
    let mut from = 0;
    for k in 1..ticks.len() {
        if !too_slow(from, k) || k == ticks.len() - 1 {
            kept.push(k);
            from = k;
        }
    }
    while kept.len() > 2 && too_slow(kept[kept.len() - 2], kept[kept.len() - 1]) {
        kept.remove(kept.len() - 2);
    }
    let steps = kept
        .windows(2)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            let beats = f64::from(ticks[b] - ticks[a]) / f64::from(TICKS_PER_BEAT);
            let micros = ((times[b] - times[a]) * 1e6 / beats).round();
            TempoStep {
                tick: ticks[a],
                micros_per_beat: micros.clamp(1.0, f64::from((1_u32 << 24) - 1)) as u32,
            }
        })
        .collect();
    (steps, end)
}

/// The plan's time at every beat, s: when the head has come a whole number of strides.
pub fn beat_times_s(plan: &TempoPlan, stride_m: f64) -> Vec<f64> {
    let beats = ((plan.span_m.1 - plan.span_m.0) / stride_m).floor() as usize;
    (0..=beats)
        .map(|n| plan.at_station(plan.span_m.0 + stride_m * n as f64).0)
        .collect()
}

/// `tempo.mid`: one track with the drum's time signature, the tempo map of `plan` and a
/// click on every beat (channel 10, accented on the first beat of a bar).
pub fn tempo_midi(plan: &TempoPlan, drum: Drum) -> Result<Vec<u8>, String> {
    let (steps, end) = tempo_map(plan, drum.stride_m);
    let beats = end / u32::from(TICKS_PER_BEAT);
    // (tick, order at a tick, event): meta first, then note-offs, then note-ons.
    let mut events: Vec<(u32, u8, TrackEventKind<'static>)> = Vec::new();
    let numerator = u8::try_from(drum.beats_per_bar).map_err(|_| {
        format!(
            "{} beats a bar do not fit a MIDI time signature (at most 255)",
            drum.beats_per_bar
        )
    })?;
    // n/4 time, 24 MIDI clocks a metronome click, 8 thirty-seconds a quarter.
    events.push((
        0,
        0,
        TrackEventKind::Meta(MetaMessage::TimeSignature(numerator, 2, 24, 8)),
    ));
    for s in &steps {
        events.push((
            s.tick,
            0,
            TrackEventKind::Meta(MetaMessage::Tempo(u24::new(s.micros_per_beat))),
        ));
    }
    let click = |key: u8, vel: u8| TrackEventKind::Midi {
        channel: u4::new(DRUM_CHANNEL),
        message: if vel > 0 {
            MidiMessage::NoteOn {
                key: u7::new(key),
                vel: u7::new(vel),
            }
        } else {
            MidiMessage::NoteOff {
                key: u7::new(key),
                vel: u7::new(0),
            }
        },
    };
    let length = u32::from(TICKS_PER_BEAT) / 8;
    for n in 0..=beats {
        let tick = n * u32::from(TICKS_PER_BEAT);
        if tick >= end {
            break;
        }
        let (key, vel) = if n % drum.beats_per_bar == 0 {
            (ACCENT_KEY, 120)
        } else {
            (BEAT_KEY, 90)
        };
        events.push((tick, 2, click(key, vel)));
        events.push(((tick + length).min(end), 1, click(key, 0)));
    }
    events.sort_by_key(|e| (e.0, e.1));
    let mut track = Vec::with_capacity(events.len() + 1);
    let mut at = 0;
    for (tick, _, kind) in events {
        track.push(TrackEvent {
            delta: u28::new(tick - at),
            kind,
        });
        at = tick;
    }
    track.push(TrackEvent {
        delta: u28::new(end - at),
        kind: TrackEventKind::Meta(MetaMessage::EndOfTrack),
    });
    let mut smf = Smf::new(Header::new(
        Format::SingleTrack,
        Timing::Metrical(u15::new(TICKS_PER_BEAT)),
    ));
    smf.tracks.push(track);
    let mut bytes = Vec::new();
    smf.write_std(&mut bytes).map_err(|e| e.to_string())?;
    Ok(bytes)
}

/// `tempo.wav`: a 16-bit mono click at [`SAMPLE_RATE_HZ`], as long as the plan, with a short
/// decaying tone on every beat (higher on the bar's first).
pub fn click_wav(plan: &TempoPlan, drum: Drum) -> Result<Vec<u8>, String> {
    let rate = f64::from(SAMPLE_RATE_HZ);
    let samples = (plan.time_s * rate).round() as usize;
    let mut pcm = vec![0_i16; samples];
    let click_len = (0.03 * rate) as usize;
    for (n, t) in beat_times_s(plan, drum.stride_m).into_iter().enumerate() {
        let start = (t * rate).round() as usize;
        let (hz, amp) = if n % drum.beats_per_bar as usize == 0 {
            (1760.0, 0.8)
        } else {
            (880.0, 0.5)
        };
        for (j, s) in pcm.iter_mut().skip(start).take(click_len).enumerate() {
            let tau = j as f64 / rate;
            let v = amp * (-tau / 0.006).exp() * (std::f64::consts::TAU * hz * tau).sin();
            *s = (v * f64::from(i16::MAX)) as i16;
        }
    }
    let spec = hound::WavSpec {
        channels: 1,
        sample_rate: SAMPLE_RATE_HZ,
        bits_per_sample: 16,
        sample_format: hound::SampleFormat::Int,
    };
    let mut cursor = std::io::Cursor::new(Vec::with_capacity(2 * samples + 44));
    {
        let mut w = hound::WavWriter::new(&mut cursor, spec).map_err(|e| e.to_string())?;
        let mut w16 = w.get_i16_writer(samples as u32);
        for s in pcm {
            w16.write_sample(s);
        }
        w16.flush().map_err(|e| e.to_string())?;
        w.finalize().map_err(|e| e.to_string())?;
    }
    Ok(cursor.into_inner())
}
