"""``document_json`` gives, byte for byte, what the explorer's API answers: the package and
``dragon serve`` call the same function of the answers layer. (The CLI's ``--json`` is held
to the API's bytes by the Rust test ``one_document.rs``.)"""

import json
import subprocess
import urllib.request

import pytest

import bench_dragon as bd

QUESTIONS = ["coil", "collide", "min-pitch", "turn", "max-speed", "perform", "tempo"]
CHANGED = {"dragon": {"benches": 120}, "coil": {"pitch_m": 0.6},
           "turn": {"ratio": 1.5, "radius_m": 4.2}}


@pytest.fixture(scope="module")
def served(dragon_bin):
    """A ``dragon serve`` on a free loopback port; its base URL."""
    process = subprocess.Popen(
        [str(dragon_bin), "serve", "--port", "0"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )
    try:
        line = process.stdout.readline()
        assert "http://" in line, line + process.stderr.read()
        url = line[line.index("http://"):].split()[0]
        yield url.rstrip("/")
    finally:
        process.terminate()
        process.wait(timeout=30)


def api_bytes(base, question, config):
    body = json.dumps({"config": config}).encode()
    request = urllib.request.Request(
        f"{base}/api/{question}", data=body, headers={"Content-Type": "application/json"},
    )
    with urllib.request.urlopen(request, timeout=300) as reply:
        assert reply.status == 200
        return reply.read()


@pytest.mark.parametrize("config", [None, CHANGED], ids=["contest", "changed"])
@pytest.mark.parametrize("question", QUESTIONS)
def test_document_json_is_the_api_answer_byte_for_byte(served, question, config):
    text = bd.document_json(question, config)
    assert text.encode() == api_bytes(served, question, config)


def test_document_json_parses_to_the_question_function_dict():
    assert json.loads(bd.document_json("turn")) == bd.turn()


def test_an_unknown_question_names_the_choices():
    with pytest.raises(ValueError, match="question: .*one of coil, collide, min-pitch"):
        bd.document_json("solve")
