"""`lognav.machine`: the record of the machine a run trained on."""

from lognav.machine import KERNEL_ENV, NUMERIC_FLAGS, describe, machine_info


def test_machine_info_names_the_cpu_its_numeric_flags_and_the_kernel_pins(monkeypatch):
    for k in KERNEL_ENV:
        monkeypatch.delenv(k, raising=False)
    monkeypatch.setenv("ONEDNN_MAX_CPU_ISA", "AVX512_CORE")
    info = machine_info()
    assert info["cpu"] and info["logical_cores"] >= 1
    assert set(info["cpu_flags"]) <= set(NUMERIC_FLAGS)
    assert info["kernel_env"] == {"ONEDNN_MAX_CPU_ISA": "AVX512_CORE"}
    assert isinstance(info["aten_capability"], str) and info["aten_capability"]
    line = describe(info)
    assert line.startswith(info["cpu"]) and "ONEDNN_MAX_CPU_ISA=AVX512_CORE" in line


def test_describe_reads_records_with_fewer_keys():
    assert describe({"cpu": "Intel Xeon", "logical_cores": 2, "torch": "2.13.0"}) == (
        "Intel Xeon, 2 logical cores, torch 2.13.0"
    )
    assert describe({"cpu": "old", "cpu_flags": [], "logical_cores": 2, "torch": "2.3"}) == (
        "old (no AVX2), 2 logical cores, torch 2.3"
    )


def test_the_card_names_each_machine_once_per_stretch_of_calls():
    from lognav.ship import trained_on

    a = {"cpu": "AMD EPYC", "cpu_flags": ["avx2"], "logical_cores": 2, "torch": "2.13.0"}
    b = {**a, "cpu": "Intel Xeon", "gpu": "NVIDIA H100"}
    line = trained_on([{**a, "from_epoch": 0}, {**a, "from_epoch": 40}, {**b, "from_epoch": 90}])
    assert line == (
        "AMD EPYC (avx2), 2 logical cores, torch 2.13.0 from epoch 0; "
        "Intel Xeon (avx2), 2 logical cores, torch 2.13.0, GPU NVIDIA H100 from epoch 90"
    )
    assert trained_on(None).startswith("not recorded")
