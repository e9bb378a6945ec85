# bash completion for raytrace: its options, the words they take, scene files (*.txt) for the
# first argument and images (*.tga, *.png) for the second. Installed as
# share/bash-completion/completions/raytrace, where bash-completion loads it on first use.
_raytrace() {
    local cur prev words cword
    _init_completion || return

    case $prev in
        --backend) COMPREPLY=($(compgen -W 'gpu cpu' -- "$cur")); return ;;
        --method) COMPREPLY=($(compgen -W 'auto seed robust double' -- "$cur")); return ;;
        --accel) COMPREPLY=($(compgen -W 'auto none bvh cells' -- "$cur")); return ;;
        --format) COMPREPLY=($(compgen -W 'tga png' -- "$cur")); return ;;
        --spp) COMPREPLY=($(compgen -W '1 adaptive 4 9 16 64 256 1024' -- "$cur")); return ;;
        --stats-json) _filedir json; return ;;
        --device | --threads | --frames | --max-memory | --band-rows | --progress-after | \
            --adaptive-threshold)
            return ;;
    esac

    if [[ $cur == -* ]]; then
        COMPREPLY=($(compgen -W '--help --version --format --backend --method --accel --spp
            --adaptive-threshold --device --list-devices --threads --validate
            --validate-thorough --stats --stats-json --preview --frames --max-memory
            --band-rows --quiet --progress-after' -- "$cur"))
        return
    fi

    # Which positional argument this is: the words so far that are neither options nor the
    # values of options that take one.
    local i positional=0
    for ((i = 1; i < cword; i++)); do
        case ${words[i]} in
            --backend | --method | --accel | --format | --spp | --stats-json | --device | \
                --threads | --frames | --max-memory | --band-rows | --progress-after | \
                --adaptive-threshold)
                ((i++)) ;;
            -?*) ;;
            *) ((positional++)) ;;
        esac
    done
    if ((positional == 0)); then
        _filedir txt
    else
        _filedir '@(tga|png)'
    fi
} &&
    complete -F _raytrace raytrace
