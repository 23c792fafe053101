# hapticboard report: the thesis's analysis of a study (docs/report.md).
# Run by `hapticboard report` (game/app/report_command.cpp) as
#   Rscript --vanilla report.R --in DIR|CSV --out DIR [--measures A,B|all]
#     [--no-outliers] [--cases subject|trial] [--responses CSV] [--log CSV]
#     [--questionnaires DIR]
# Exit status: 0 done, 2 bad input (one line naming file, line and column),
# 1 any other failure. The report is built in a temporary folder beside
# --out and renamed into place at the end.

analysis_dir <- local({
  arg <- grep("^--file=", commandArgs(FALSE), value = TRUE)
  dirname(normalizePath(sub("^--file=", "", arg[1])))
})
for (f in c("input.R", "stats.R", "measures.R", "tables.R", "render.R", "figures.R", "figures_runs.R",
            "exchange_tables.R", "questionnaire.R", "sections.R")) {
  source(file.path(analysis_dir, f))
}

kUsage <- paste("report.R --in DIR|CSV --out DIR [--measures A,B|all] [--no-outliers]",
                "[--cases subject|trial] [--responses CSV] [--log CSV]")

parse_args <- function(args) {
  o <- list(outliers = TRUE, measures = character(0), responses = "", log = "", out = "", input = "",
            cases = "subject",
            questionnaires = file.path(analysis_dir, "..", "..", "assets", "questionnaires"))
  valued <- c("--in" = "input", "--out" = "out", "--measures" = "measures",
              "--responses" = "responses", "--log" = "log", "--questionnaires" = "questionnaires",
              "--cases" = "cases")
  i <- 1
  while (i <= length(args)) {
    a <- args[i]
    if (a == "--no-outliers") {
      o$outliers <- FALSE
    } else if (a %in% names(valued)) {
      if (i == length(args) || !nzchar(args[i + 1])) fail_input("", 0, a, "needs a value")
      o[[valued[[a]]]] <- args[i + 1]
      i <- i + 1
    } else {
      fail_input("", 0, a, paste("unknown option; usage:", kUsage))
    }
    i <- i + 1
  }
  if (!nzchar(o$input)) fail_input("", 0, "--in", "required")
  if (!(o$cases %in% kCases)) {
    fail_input("", 0, "--cases",
               paste0(quoted(o$cases), " is not one of ", paste(kCases, collapse = ", ")))
  }
  if (length(o$measures) == 1) o$measures <- trimws(strsplit(o$measures, ",")[[1]])
  o
}

# DIR (a study's folder: DIR/trials.csv) or a CSV file
input_file <- function(input) {
  if (dir.exists(input)) {
    f <- file.path(input, "trials.csv")
    if (!file.exists(f)) fail_input(input, 0, "", "no trials.csv in this folder")
    return(f)
  }
  if (!file.exists(input)) fail_input(input, 0, "", "no such file or folder")
  input
}

default_out <- function(input) {
  base <- if (dir.exists(input)) input else dirname(input)
  file.path(base, "report")
}

# --out is new, or a report this command wrote before (it holds report.md)
check_out <- function(out) {
  if (!file.exists(out)) return(invisible())
  if (!dir.exists(out)) fail_input(out, 0, "--out", "is a file, not a folder")
  if (length(list.files(out, all.files = TRUE, no.. = TRUE)) > 0 &&
      !file.exists(file.path(out, "report.md"))) {
    fail_input(out, 0, "--out", "a folder that is neither empty nor a report")
  }
}

publish <- function(tmp, out) {
  old <- ""
  if (dir.exists(out)) {
    old <- paste0(out, ".old-", Sys.getpid())
    if (!file.rename(out, old)) stop("cannot move the old report aside: ", out)
  }
  if (!file.rename(tmp, out)) stop("cannot rename ", tmp, " to ", out)
  if (nzchar(old)) unlink(old, recursive = TRUE)
}

main <- function(args) {
  o <- parse_args(args)
  path <- input_file(o$input)
  if (!nzchar(o$out)) o$out <- default_out(o$input)
  check_out(o$out)
  study <- read_measures(path, o$measures, o$cases)
  responses <- NULL
  resp_path <- o$responses
  if (!nzchar(resp_path) && dir.exists(o$input) && file.exists(file.path(o$input, "responses.csv"))) {
    resp_path <- file.path(o$input, "responses.csv")
  }
  if (nzchar(resp_path)) responses <- read_responses(resp_path, o$questionnaires)
  if (nzchar(o$log) && !file.exists(o$log)) fail_input(o$log, 0, "--log", "no such file")
  tmp <- paste0(sub("/+$", "", o$out), ".tmp-", Sys.getpid())
  unlink(tmp, recursive = TRUE)
  dir.create(file.path(tmp, "figures"), recursive = TRUE)
  dir.create(file.path(tmp, "tables"))
  ok <- FALSE
  on.exit(if (!ok) unlink(tmp, recursive = TRUE), add = TRUE)
  build_report(study, responses, o, path, tmp)
  publish(tmp, o$out)
  ok <- TRUE
  cat("report:", file.path(o$out, "report.md"), "and report.html\n", file = stderr())
}

status <- tryCatch({
  main(commandArgs(TRUE))
  0L
}, input_error = function(e) {
  cat("hapticboard: ", conditionMessage(e), "\n", sep = "", file = stderr())
  2L
}, error = function(e) {
  cat("hapticboard: error: ", gsub("\n", " ", conditionMessage(e)), "\n", sep = "", file = stderr())
  1L
})
quit(save = "no", status = status)
