//! What a run that does not finish removes: the files it wrote and the directories it made
//! for them, and nothing else. In a process of its own, since the list of a run's files is the
//! process's.

use dragon_io::atomic::remove_this_run;
use dragon_io::write_atomic;

#[test]
fn a_run_removed_takes_its_files_and_the_directories_made_for_them_only() {
    let dir = tempfile::tempdir().unwrap();
    let kept = dir.path().join("kept.txt");
    std::fs::write(&kept, b"not of this run").unwrap();
    write_atomic(&dir.path().join("res/figures/a.svg"), b"<svg/>").unwrap();
    write_atomic(&dir.path().join("res/b.csv"), b"x").unwrap();
    assert_eq!(remove_this_run(), 2);
    assert!(
        !dir.path().join("res").exists(),
        "the directories it made go"
    );
    assert!(kept.exists(), "a file this run did not write stays");

    // A directory that was there before stays, even when the run emptied it; one that holds a
    // file of someone else stays too.
    let before = dir.path().join("before");
    std::fs::create_dir(&before).unwrap();
    write_atomic(&before.join("c.csv"), b"x").unwrap();
    write_atomic(&dir.path().join("shared/d.csv"), b"x").unwrap();
    std::fs::write(dir.path().join("shared/theirs.txt"), b"y").unwrap();
    assert_eq!(remove_this_run(), 2);
    assert!(before.is_dir() && !before.join("c.csv").exists());
    assert!(dir.path().join("shared/theirs.txt").exists());
    assert_eq!(remove_this_run(), 0, "each file is removed once");
}
