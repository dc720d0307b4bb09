# wait_for_user_instruction: say or answer something (thesis Appendix D.1).
name: wait_for_user_instruction
from: thesis
roles: [talk_to]
forms:
  - params: "[instruction]"
    meaning: >-
      say it is ready, then answer or say `instruction` to the person found before, or to the
      operator if none: `a_question` (listen to a question and answer it), `quiz` (NEW, 2024:
      answer a quiz question, as `a_question`), `your_name`,
      `the_name_of_your_team`, `the_time`, `what_time_is_it`, `the_date`, `what_day_is_today`,
      `what_day_is_tomorrow`, `the_day_of_the_month`, `the_day_of_the_week`,
      `something_about_yourself`, `your_teams_name`, `your_teams_country`,
      `your_teams_affiliation`, `a_joke`
decomposition:
  - when: {count: [0, 1]}
    subtasks:
      - [user_instruction, $1]
confirm:
  - when: {count: 0}
    say: "wait for an instruction"
  - when: {first_is: a_question}
    say: "answer a question"
  - when: {first_is: quiz}
    say: "answer a quiz"
  - "tell {1:robot}"
explain:
  - when: {first_is: a_question}
    say: "listen to a question and answer it"
  - when: {first_is: quiz}
    say: "listen to a quiz question and answer it"
  - "tell {1}"
  - "tell what I was asked"
evaluation:
  skills: [say, listen, say]
