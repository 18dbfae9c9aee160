// The designer's built-in example figures, as `[route]` tables. The routes of the project's
// `routes/` directory come from the server (`/api/examples`) beside them.

// A figure-eight of two 270° loops of radius R joined by two straight crossings of 2R at
// right angles through the start's diagonal: it closes on itself where it began.
const R = 8;
const D = R / Math.SQRT2;

export const BUILT_IN = [
  {
    id: "contest",
    title: "contest route of question 4 (spiral in, S-turn, spiral out)",
    route: {
      clock_segment: 2,
      segment: [
        { kind: "spiral_in", pitch_m: 1.7, from_r_m: 17, to_r_m: 4.5, turn: "right" },
        { kind: "s_turn", ratio: 2 },
        { kind: "spiral_out", to_r_m: 17 },
      ],
    },
  },
  {
    id: "figure-eight",
    title: "figure-eight (two 8 m loops crossing)",
    route: {
      start: [-D, -D],
      heading_deg: 45,
      segment: [
        { kind: "line", length_m: 2 * R },
        { kind: "arc", radius_m: R, angle_deg: 270, turn: "left" },
        { kind: "line", length_m: 2 * R },
        { kind: "arc", radius_m: R, angle_deg: 270, turn: "right" },
      ],
    },
  },
  {
    id: "circle-parade",
    title: "circle parade (in, twice round a 20 m circle, out)",
    route: {
      start: [-40, -20],
      heading_deg: 0,
      clock_segment: 2,
      segment: [
        { kind: "line", length_m: 40 },
        { kind: "arc", radius_m: 20, angle_deg: 360, turn: "left" },
        { kind: "arc", radius_m: 20, angle_deg: 360, turn: "left" },
        { kind: "line", length_m: 40 },
      ],
    },
  },
];
